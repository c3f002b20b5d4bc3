// Nice steps, ticks, limits and labels.
#include "plot/ticks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace biped::plot {
namespace {

/// True if s = m * 10^k with m in {1, 2, 5}.
bool is_nice(double s) {
  const double e = std::floor(std::log10(s) + 1e-9);
  const double m = s / std::pow(10.0, e);
  for (double c : {1.0, 2.0, 5.0})
    if (std::abs(m - c) < 1e-9) return true;
  return false;
}

/// The largest nice step strictly below s.
double previous_nice(double s) {
  const double e = std::floor(std::log10(s) + 1e-9);
  const double m = std::round(s / std::pow(10.0, e));
  if (m == 1.0) return 0.5 * std::pow(10.0, e);
  if (m == 2.0) return 1.0 * std::pow(10.0, e);
  return 2.0 * std::pow(10.0, e);
}

TEST(PlotTicks, NiceStepIsTheSmallest125StepAboveSpanOverTarget) {
  for (double span : {1e-4, 0.0037, 0.05, 0.3, 1.0, 1.7, 4.8, 9.99, 10.0, 37.0, 560.0, 1e6}) {
    for (int target : {2, 3, 5, 6, 8, 10}) {
      const double s = nice_step(span, target);
      EXPECT_TRUE(is_nice(s)) << span << " / " << target << " -> " << s;
      EXPECT_GE(s * (1 + 1e-12), span / target) << span << " / " << target;
      EXPECT_LT(previous_nice(s), span / target) << span << " / " << target << " -> " << s;
    }
  }
}

TEST(PlotTicks, TicksAreMultiplesOfTheStepInsideAndCoveringTheRange) {
  const std::vector<Range> ranges{{0.0, 1.0}, {-0.23, 0.41}, {0.8, 4.8}, {-1050.0, 20.0}, {1e-3, 2e-3}};
  for (const Range& r : ranges) {
    const Ticks t = nice_ticks(r, 6);
    ASSERT_GE(t.values.size(), 2u) << r.min << " .. " << r.max;
    ASSERT_EQ(t.values.size(), t.labels.size());
    EXPECT_TRUE(is_nice(t.step));
    for (std::size_t i = 0; i < t.values.size(); ++i) {
      const double v = t.values[i];
      EXPECT_GE(v, r.min - 1e-9 * t.step);
      EXPECT_LE(v, r.max + 1e-9 * t.step);
      EXPECT_NEAR(v / t.step, std::round(v / t.step), 1e-9);
      if (i > 0) {
        EXPECT_NEAR(v - t.values[i - 1], t.step, 1e-9 * t.step);
      }
    }
    // Covering: no room for another tick below the first or above the last.
    EXPECT_LT(t.values.front() - t.step, r.min);
    EXPECT_GT(t.values.back() + t.step, r.max);
  }
}

TEST(PlotTicks, TickValuesAreExactDecimals) {
  const Ticks t = ticks_in_range({0.0, 1.0}, 0.1);
  ASSERT_EQ(t.values.size(), 11u);
  EXPECT_EQ(t.values[3], 0.3);  // 3 * 0.1 would give 0.30000000000000004
  EXPECT_EQ(t.values[7], 0.7);
  EXPECT_EQ(t.labels[3], "0.3");
  EXPECT_EQ(t.labels[10], "1.0");
}

TEST(PlotTicks, NiceLimitsContainPaddedDataOnHalfSteps) {
  struct Case {
    double lo, hi;
  };
  for (const Case c : {Case{0.0, 1.0}, Case{-0.07, 0.93}, Case{3.2, 3.9}, Case{-560.0, 12.0}, Case{0.0, 4.8}}) {
    const Range r = nice_limits(c.lo, c.hi, 6, 0.04);
    const double pad = 0.04 * (c.hi - c.lo);
    EXPECT_LE(r.min, c.lo - pad + 1e-12);
    EXPECT_GE(r.max, c.hi + pad - 1e-12);
    const double half = 0.5 * nice_step(c.hi - c.lo + 2 * pad, 6);
    EXPECT_NEAR(r.min / half, std::round(r.min / half), 1e-9);
    EXPECT_NEAR(r.max / half, std::round(r.max / half), 1e-9);
    // Not wasteful: at most half a step beyond the padded data on each side.
    EXPECT_LT(c.lo - pad - r.min, half + 1e-9);
    EXPECT_LT(r.max - (c.hi + pad), half + 1e-9);
  }
  const Range zero_pad = nice_limits(0.0, 4.8, 8, 0.0);
  EXPECT_EQ(zero_pad.min, 0.0);
  EXPECT_DOUBLE_EQ(zero_pad.max, 5.0);
}

TEST(PlotTicks, DegenerateAndNonFiniteData) {
  const Range one = nice_limits(2.0, 2.0, 6, 0.0);
  EXPECT_LT(one.min, 2.0);
  EXPECT_GT(one.max, 2.0);
  const Range zero = nice_limits(0.0, 0.0, 6, 0.0);
  EXPECT_LT(zero.min, 0.0);
  EXPECT_GT(zero.max, 0.0);
  const Range bad = nice_limits(std::nan(""), 1.0, 6, 0.0);
  EXPECT_EQ(bad.min, 0.0);
  EXPECT_EQ(bad.max, 1.0);
  EXPECT_TRUE(ticks_in_range({0.0, 1.0}, 0.0).values.empty());
}

TEST(PlotTicks, LabelsUseDecimalsOfTheStep) {
  EXPECT_EQ(format_tick(15.0, 5.0), "15");
  EXPECT_EQ(format_tick(0.25, 0.05), "0.25");
  EXPECT_EQ(format_tick(-0.0, 0.1), "0.0");
  EXPECT_EQ(format_tick(-1e-17, 0.1), "0.0");
  EXPECT_EQ(format_tick(-0.2, 0.1), "-0.2");
  EXPECT_EQ(format_tick(1000.0, 500.0), "1000");
  EXPECT_EQ(format_tick(0.002, 0.001), "0.002");
}

}  // namespace
}  // namespace biped::plot
