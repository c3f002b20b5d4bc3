#include "plot/tuning_figures.h"

#include <cmath>
#include <string>

#include "base/input_error.h"

namespace biped::plot {
namespace {

// Finite values only (the plot layer treats NaN as a gap; +inf would break the limits).
std::vector<double> finite_or_nan(const std::vector<double>& v) {
  std::vector<double> out(v);
  for (double& x : out) {
    if (!std::isfinite(x)) x = std::nan("");
  }
  return out;
}

}  // namespace

Figure threshold_curve_figure(const ThresholdCurve& c) {
  const std::size_t n = c.threshold.size();
  if (n == 0) throw InputError("threshold curve '" + c.title + "': no points");
  for (const std::vector<double>* v : {&c.predicted_false_per_1000, &c.measured_false_per_1000, &c.predicted_mean_delay_ms,
                                       &c.measured_median_delay_ms, &c.measured_p90_delay_ms}) {
    if (v->size() != n) throw InputError("threshold curve '" + c.title + "': vectors of different lengths");
  }
  FigureOptions fo;
  fo.width_px = 1400;
  fo.height_px = 1000;
  Figure fig(2, 1, fo);
  fig.set_title(c.title);
  SeriesStyle grey;
  grey.color = {120, 120, 120};
  grey.line = LineStyle::kDashed;
  Axes& a = fig.axes(0, 0);
  a.set_title("false detections (first crossings while the truth shows the foot free)");
  a.set_xlabel(c.axis_label, c.axis_unit);
  a.set_ylabel("false detections per 1000 swings");
  a.plot(c.threshold, finite_or_nan(c.predicted_false_per_1000), "predicted (fitted tail model)");
  a.plot(c.threshold, finite_or_nan(c.measured_false_per_1000), "measured (re-detection)");
  a.hline(c.bound_per_1000, "bound", grey);
  a.event(c.current, "current");
  a.event(c.tuned, "tuned", {200, 40, 40});
  a.set_legend(LegendLocation::kUpperRight);
  Axes& b = fig.axes(1, 0);
  b.set_title("delay from the true contact to the first crossing");
  b.set_xlabel(c.axis_label, c.axis_unit);
  b.set_ylabel("delay", "ms");
  b.plot(c.threshold, finite_or_nan(c.predicted_mean_delay_ms), "predicted mean (fitted rise)");
  b.plot(c.threshold, finite_or_nan(c.measured_median_delay_ms), "measured median");
  b.plot(c.threshold, finite_or_nan(c.measured_p90_delay_ms), "measured p90");
  b.event(c.current, "current");
  b.event(c.tuned, "tuned", {200, 40, 40});
  b.set_legend(LegendLocation::kUpperLeft);
  return fig;
}

Figure residual_figure(const std::vector<ResidualPanel>& panels, const std::string& title) {
  if (panels.empty() || panels.size() > 4) {
    throw InputError("residual figure '" + title + "': " + std::to_string(panels.size()) + " panels, expected 1 to 4");
  }
  FigureOptions fo;
  fo.width_px = 1400;
  fo.height_px = 420 * static_cast<int>(panels.size()) + 80;
  Figure fig(static_cast<int>(panels.size()), 1, fo);
  fig.set_title(title);
  SeriesStyle grey;
  grey.color = {120, 120, 120};
  grey.line = LineStyle::kDashed;
  SeriesStyle dots;
  dots.marker = Marker::kCircle;
  dots.marker_size_px = 3.0;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const ResidualPanel& p = panels[i];
    if (p.x.size() != p.y.size()) throw InputError("residual panel '" + p.title + "': x and y of different lengths");
    Axes& a = fig.axes(static_cast<int>(i), 0);
    a.set_title(p.title);
    a.set_xlabel(p.xlabel, p.xunit);
    a.set_ylabel(p.ylabel, p.yunit);
    a.scatter(p.x, finite_or_nan(p.y), "", dots);
    a.hline(0.0, "", grey);
    a.set_legend(LegendLocation::kNone);
  }
  return fig;
}

}  // namespace biped::plot
