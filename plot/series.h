// A generic table of time series (what the plots read from a log) and a time plot built from
// a list of them: the second step turns log channels into Series and calls these.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "plot/figure.h"

namespace biped::plot {

/// One named signal sampled at times t_s (seconds, increasing); v in `unit`.
struct Series {
  std::string name;            ///< legend entry, e.g. "ZMP x (measured)"
  std::string unit;            ///< unit of v, e.g. "m", "N"
  std::vector<double> t_s;     ///< sample times [s], non-decreasing, finite
  std::vector<double> v;       ///< values, same size as t_s; NaN leaves a gap
  /// Throws biped::InputError naming the series when sizes differ or times are not finite and
  /// non-decreasing.
  void validate() const;
};

/// A shaded time interval [t0_s, t1_s] (support phases); same name => one legend entry.
struct TimeSpan {
  double t0_s = 0.0;            ///< start [s]
  double t1_s = 0.0;            ///< end [s]
  std::string name;             ///< legend entry ("" for none)
  Color color{120, 120, 120};   ///< shade colour
  double alpha = 0.15;          ///< opacity in [0, 1]
};

/// A vertical event marker at t_s with a short label (contact detection, release, ...).
struct TimeEvent {
  double t_s = 0.0;            ///< time of the event [s]
  std::string label;           ///< short text above the box ("" for none)
  Color color{90, 90, 90};     ///< line and label colour
};

/// A band between two series sampled at the same times (support-polygon bounds).
struct TimeBand {
  Series low;                   ///< lower bound
  Series high;                  ///< upper bound, same t_s as low
  std::string name;             ///< legend entry
  Color color{150, 150, 150};   ///< fill colour
  double alpha = 0.25;          ///< opacity in [0, 1]
};

/// A horizontal threshold line.
struct Threshold {
  double value = 0.0;           ///< y value (the panel's unit)
  std::string name;             ///< legend entry
  SeriesStyle style{{120, 120, 120}, LineStyle::kDashed, 1.5};  ///< look of the line
};

/// Everything drawn on one time Axes.
struct TimePanel {
  std::string title;                  ///< drawn above the panel
  std::string y_label;                ///< without unit; the unit is taken from the series
  std::vector<Series> series;         ///< drawn with the default style cycle unless styles given
  std::vector<SeriesStyle> styles;    ///< optional, one per series (empty: defaults)
  std::vector<TimeBand> bands;        ///< filled bands, under the series
  std::vector<TimeSpan> spans;        ///< shaded intervals, under everything
  std::vector<TimeEvent> events;      ///< vertical markers, over the series
  std::vector<Threshold> thresholds;  ///< horizontal lines
  std::optional<Range> y_limits;      ///< fixed y range (default automatic)
};

/// The unit shared by all series ("" if they disagree or there are none).
std::string common_unit(const std::vector<Series>& series);

/// Draws a panel on `ax`: x label "time [s]", y label "y_label [unit]", spans, bands,
/// thresholds, series and events. Same-named spans get one legend entry. Validates the series.
void draw_time_panel(Axes& ax, const TimePanel& panel);

/// A figure of panels stacked vertically, all with the same time range (the union of the
/// panels' times unless t_range is given).
Figure time_figure(const std::vector<TimePanel>& panels, const std::string& title,
                   const FigureOptions& options = {}, const std::optional<Range>& t_range = std::nullopt);

}  // namespace biped::plot
