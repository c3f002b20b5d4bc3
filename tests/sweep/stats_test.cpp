// Wilson intervals and the exact McNemar test against values computed by hand and against their
// definitions.
#include "sweep/stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace biped::sweep {
namespace {

TEST(Wilson, KnownIntervals) {
  const RateInterval r = wilson_interval(576, 600);  // 96.0 % (94.1-97.3 %)
  EXPECT_DOUBLE_EQ(r.rate, 0.96);
  EXPECT_NEAR(r.low, 0.9412, 1e-4);
  EXPECT_NEAR(r.high, 0.9730, 1e-4);
  const RateInterval all = wilson_interval(20, 20);
  EXPECT_NEAR(all.low, 0.8389, 1e-4);
  EXPECT_EQ(all.high, 1.0);
  const RateInterval none = wilson_interval(0, 10);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.2775, 1e-4);
  const RateInterval empty = wilson_interval(0, 0);
  EXPECT_EQ(empty.low, 0.0);
  EXPECT_EQ(empty.high, 1.0);
}

TEST(Wilson, IntervalContainsTheRateAndNarrowsWithN) {
  double width = 1.0;
  for (int n = 10; n <= 10000; n *= 10) {
    const RateInterval r = wilson_interval(n / 2, n);
    EXPECT_LE(r.low, r.rate);
    EXPECT_GE(r.high, r.rate);
    EXPECT_LT(r.high - r.low, width);
    width = r.high - r.low;
  }
}

TEST(McNemar, ExactBinomialTail) {
  EXPECT_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_NEAR(mcnemar_exact_p(0, 5), 2.0 / 32.0, 1e-12);          // 2 * 0.5^5
  EXPECT_NEAR(mcnemar_exact_p(1, 9), 2.0 * 11.0 / 1024.0, 1e-12);  // 2 * (1 + 10) / 2^10
  EXPECT_NEAR(mcnemar_exact_p(9, 1), mcnemar_exact_p(1, 9), 1e-15);
  EXPECT_EQ(mcnemar_exact_p(5, 5), 1.0);
  // Large counts stay finite and in (0, 1]: 17 against 34 is p = 0.0241.
  const double p = mcnemar_exact_p(17, 34);
  EXPECT_GT(p, 0.01);
  EXPECT_LT(p, 0.03);
  EXPECT_GT(mcnemar_exact_p(2000, 2100), 0.0);
}

}  // namespace
}  // namespace biped::sweep
