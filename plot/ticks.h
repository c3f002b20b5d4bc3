// "Nice" axis limits and ticks: steps of 1, 2 or 5 times a power of ten, labels formatted with
// just enough decimals for the step. Pure functions, no drawing.
#pragma once

#include <string>
#include <vector>

namespace biped::plot {

/// A closed interval of data values (the caller's unit).
struct Range {
  double min = 0.0;  ///< lower limit
  double max = 1.0;  ///< upper limit
  /// max - min (data unit).
  double span() const { return max - min; }
};

/// Tick positions (data values, increasing) and their labels, one per value.
struct Ticks {
  std::vector<double> values;
  std::vector<std::string> labels;
  double step = 0.0;  ///< distance between consecutive ticks (data unit)
};

/// The smallest step of the form {1, 2, 5} x 10^k that is >= span / target_count.
/// span > 0 and target_count >= 1 (else the step for span 1, one tick).
double nice_step(double span, int target_count);

/// Every multiple of `step` inside [range.min, range.max] (with a tolerance of 1e-9 step),
/// labelled by format_tick. Values are computed as integer * step (no accumulated error).
Ticks ticks_in_range(const Range& range, double step);

/// Ticks for a given range, about target_count of them.
Ticks nice_ticks(const Range& range, int target_count);

/// Limits for data in [data_min, data_max]: widened by pad_fraction of the span on each side,
/// then rounded outward to multiples of half the nice step. A degenerate span is widened
/// around the value; non-finite input gives [0, 1].
Range nice_limits(double data_min, double data_max, int target_count, double pad_fraction);

/// Label of tick value v for a given step: fixed-point with as many decimals as the step needs
/// (at most 9), "-0" printed as "0".
std::string format_tick(double v, double step);

}  // namespace biped::plot
