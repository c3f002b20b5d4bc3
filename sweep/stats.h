// The statistics of sweep reports: a rate with its 95 % Wilson score interval, and the exact
// McNemar test of two settings walked on the same cases.
#pragma once

namespace biped::sweep {

/// A binomial rate k / n with its Wilson score interval at z (1.96: 95 %).
struct RateInterval {
  int successes = 0;
  int trials = 0;
  double rate = 0.0;  ///< k / n (0 for n = 0)
  double low = 0.0;   ///< interval bounds in [0, 1] (0 and 1 for n = 0)
  double high = 1.0;
};

/// Wilson score interval of k successes in n trials (requires 0 <= k <= n).
RateInterval wilson_interval(int successes, int trials, double z = 1.959963984540054);

/// Two-sided exact McNemar p-value for b cases that only A passed and c that only B passed: the
/// binomial test of min(b, c) in b + c trials at 1/2, doubled, at most 1 (1 when b + c = 0).
double mcnemar_exact_p(int b, int c);

}  // namespace biped::sweep
