#include "sweep/stats.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace biped::sweep {

RateInterval wilson_interval(int k, int n, double z) {
  assert(k >= 0 && k <= n);
  RateInterval r;
  r.successes = k;
  r.trials = n;
  if (n <= 0) return r;
  const double p = static_cast<double>(k) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  r.rate = p;
  r.low = std::max(0.0, centre - half);
  r.high = std::min(1.0, centre + half);
  if (k == 0) r.low = 0.0;
  if (k == n) r.high = 1.0;
  return r;
}

double mcnemar_exact_p(int b, int c) {
  assert(b >= 0 && c >= 0);
  const int n = b + c;
  if (n == 0) return 1.0;
  const int k = std::min(b, c);
  // P(X <= k) for X ~ Binomial(n, 1/2), summed in log space (n may be in the thousands).
  const double log_half_n = n * std::log(0.5);
  double tail = 0.0;
  for (int i = 0; i <= k; ++i) {
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) + log_half_n);
  }
  return std::min(1.0, 2.0 * tail);
}

}  // namespace biped::sweep
