#include "plot/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace biped::plot {

namespace {

/// step = mantissa * 10^exponent with mantissa in {1, 2, 5}.
struct StepParts {
  int mantissa = 1;
  int exponent = 0;
};

StepParts decompose(double step) {
  StepParts p;
  p.exponent = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  const double m = step / std::pow(10.0, p.exponent);
  p.mantissa = m < 1.5 ? 1 : (m < 3.5 ? 2 : (m < 7.5 ? 5 : 10));
  if (p.mantissa == 10) {
    p.mantissa = 1;
    ++p.exponent;
  }
  return p;
}

/// k * step computed exactly enough that 3 * 0.1 gives 0.3 (division by an exact power of ten).
double multiple(long long k, const StepParts& p) {
  const double km = static_cast<double>(k) * p.mantissa;
  if (p.exponent >= 0) return km * std::pow(10.0, p.exponent);
  return km / std::pow(10.0, -p.exponent);
}

}  // namespace

double nice_step(double span, int target_count) {
  if (!(span > 0.0) || !std::isfinite(span) || target_count < 1) return 1.0;
  const double raw = span / target_count;
  const int e = static_cast<int>(std::floor(std::log10(raw)));
  const double base = std::pow(10.0, e);
  for (int m : {1, 2, 5, 10}) {
    const double s = m * base;
    if (s >= raw * (1.0 - 1e-12)) return m == 10 ? 10.0 * base : s;
  }
  return 10.0 * base;
}

Ticks ticks_in_range(const Range& range, double step) {
  Ticks t;
  if (!(step > 0.0) || !std::isfinite(range.min) || !std::isfinite(range.max)) return t;
  const StepParts p = decompose(step);
  t.step = multiple(1, p);
  const double tol = 1e-9;
  const long long k0 = static_cast<long long>(std::ceil(range.min / t.step - tol));
  const long long k1 = static_cast<long long>(std::floor(range.max / t.step + tol));
  for (long long k = k0; k <= k1 && t.values.size() < 1000; ++k) {
    const double v = multiple(k, p);
    t.values.push_back(v);
    t.labels.push_back(format_tick(v, t.step));
  }
  return t;
}

Ticks nice_ticks(const Range& range, int target_count) {
  return ticks_in_range(range, nice_step(range.span(), target_count));
}

Range nice_limits(double data_min, double data_max, int target_count, double pad_fraction) {
  if (!std::isfinite(data_min) || !std::isfinite(data_max) || data_min > data_max) return {0.0, 1.0};
  double lo = data_min;
  double hi = data_max;
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double w = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= w;
    hi += w;
  }
  const double pad = std::max(pad_fraction, 0.0) * (hi - lo);
  lo -= pad;
  hi += pad;
  const double half = 0.5 * nice_step(hi - lo, target_count);
  const double tol = 1e-9;
  Range r;
  r.min = std::floor(lo / half + tol) * half;
  r.max = std::ceil(hi / half - tol) * half;
  return r;
}

std::string format_tick(double v, double step) {
  int decimals = 0;
  if (step > 0.0 && std::isfinite(step)) {
    decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    decimals = std::min(decimals, 9);
    if (std::abs(v) < 1e-9 * step) v = 0.0;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s(buf);
  if (s.size() >= 2 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace biped::plot
