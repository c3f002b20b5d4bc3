// The figures of a parameter sweep (`biped sweep report`): heat maps of the walked rate over
// block height x collision phase, one panel per variant, and the walked rate of each variant with
// its 95 % interval. Built from counts the caller has already aggregated: no log, no file, no
// statistics beyond walked / total.
#pragma once

#include <string>
#include <vector>

#include "plot/figure.h"

namespace biped::plot {

/// One cell of a collision phase map: the cases of one (block height, collision phase) pair.
struct PhaseMapCell {
  double height_m = 0.0;  ///< block height, m (finite)
  double phase = 0.0;     ///< fraction of single support at which the swing meets the block, [0, 1]
  int walked = 0;         ///< cases walked without a fall, in [0, total]
  int total = 0;          ///< cases run (> 0)
};

/// A phase map panel: one heat map (e.g. one variant, or noise on / off).
struct PhaseMapPanel {
  std::string title;                ///< panel title (ASCII); the panel's walked/total is appended
  std::vector<PhaseMapCell> cells;  ///< at least one; cells of the same (height, phase) are summed
};

/// Heat map(s) of the walked rate (walked / total) over block height (y, in cm on the axis) x
/// collision phase (x, fraction of single support); one panel per entry (at most 4, two per row),
/// all on the same limits, a shared colour bar (0-100 % walked, red = falls, pale yellow = half,
/// green = walked), each cell labelled "walked/total" and each panel title followed by the panel's
/// walked/total. Cells are the rectangles between midpoints of the distinct phases / heights
/// present in their panel (an outer cell as wide as its neighbour's spacing, phase edges clipped
/// to [0, 1]; a single value gets 0.1 of phase or 1 cm); combinations of them not run are grey,
/// labelled "none". Ticks sit at the distinct values (every k-th beyond 12 phases / 16 heights).
/// Size: at least 1200 x 700 px; wider with two panels, more phases or longer titles (panels of at
/// least 520 px), taller with a second row of panels or beyond 10 heights.
/// Throws biped::InputError for no panels, more than 4, an empty panel, total <= 0, walked outside
/// [0, total], non-finite values or a phase outside [0, 1].
Figure phase_map_figure(const std::vector<PhaseMapPanel>& panels, const std::string& title);

/// One rate with its 95 % interval (e.g. walked rate of a sweep variant).
struct RateInterval {
  std::string label;  ///< e.g. the variant name (ASCII)
  int successes = 0;  ///< in [0, trials]
  int trials = 0;     ///< > 0
  double low = 0.0;   ///< interval bounds, fractions in [0, 1], low <= rate <= high
  double high = 0.0;  ///< see low
};

/// The rates as horizontal bars: one row per entry, top to bottom in the given order, labelled at
/// the left with "label   k/n (rate %)", a bar from 0 to the rate (in %) and the 95 % interval as
/// an error bar with end caps; rate axis (x) 0-100 % with ticks every 10 %. Size: 1200 px wide
/// (wider for labels over about 30 characters, so the bars keep about 800 px), 460 px high for up
/// to 5 entries, 44 px more per entry beyond (758 px for 12). Throws biped::InputError for an
/// empty list or inconsistent values (trials <= 0, successes outside [0, trials], bounds
/// non-finite, outside [0, 1] or not around successes / trials, with a tolerance of 1e-9).
Figure rate_figure(const std::vector<RateInterval>& rates, const std::string& title);

}  // namespace biped::plot
