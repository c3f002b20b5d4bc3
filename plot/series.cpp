#include "plot/series.h"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "base/input_error.h"

namespace biped::plot {

void Series::validate() const {
  if (t_s.size() != v.size()) {
    std::ostringstream os;
    os << "plot: series '" << name << "' has " << t_s.size() << " times but " << v.size() << " values";
    throw InputError(os.str());
  }
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (!std::isfinite(t_s[i]) || (i > 0 && t_s[i] < t_s[i - 1])) {
      std::ostringstream os;
      os << "plot: series '" << name << "' time t_s[" << i << "] = " << t_s[i]
         << " is not finite and non-decreasing";
      throw InputError(os.str());
    }
  }
}

std::string common_unit(const std::vector<Series>& series) {
  if (series.empty()) return "";
  for (const Series& s : series)
    if (s.unit != series.front().unit) return "";
  return series.front().unit;
}

void draw_time_panel(Axes& ax, const TimePanel& panel) {
  if (!panel.styles.empty() && panel.styles.size() != panel.series.size()) {
    std::ostringstream os;
    os << "plot: panel '" << panel.title << "' has " << panel.series.size() << " series but "
       << panel.styles.size() << " styles";
    throw InputError(os.str());
  }
  ax.set_title(panel.title);
  ax.set_xlabel("time", "s");
  std::vector<Series> all = panel.series;
  for (const TimeBand& b : panel.bands) {
    all.push_back(b.low);
    all.push_back(b.high);
  }
  ax.set_ylabel(panel.y_label, common_unit(all));
  if (panel.y_limits) ax.set_ylim(panel.y_limits->min, panel.y_limits->max);

  std::set<std::string> named;
  for (const TimeSpan& s : panel.spans) {
    const bool first = named.insert(s.name).second;
    ax.vspan(s.t0_s, s.t1_s, first ? s.name : "", s.color, s.alpha);
  }
  for (const TimeBand& b : panel.bands) {
    b.low.validate();
    b.high.validate();
    if (b.low.t_s != b.high.t_s) throw InputError("plot: band '" + b.name + "' bounds are sampled at different times");
    ax.band(b.low.t_s, b.low.v, b.high.v, b.name, b.color, b.alpha);
  }
  for (const Threshold& t : panel.thresholds) ax.hline(t.value, t.name, t.style);
  for (std::size_t i = 0; i < panel.series.size(); ++i) {
    const Series& s = panel.series[i];
    s.validate();
    if (panel.styles.empty()) {
      ax.plot(s.t_s, s.v, s.name, default_style(i));
    } else {
      ax.plot(s.t_s, s.v, s.name, panel.styles[i]);
    }
  }
  for (const TimeEvent& e : panel.events) ax.event(e.t_s, e.label, e.color);
}

Figure time_figure(const std::vector<TimePanel>& panels, const std::string& title, const FigureOptions& options,
                   const std::optional<Range>& t_range) {
  if (panels.empty()) throw InputError("plot: time_figure '" + title + "' needs at least one panel");
  Figure fig(static_cast<int>(panels.size()), 1, options);
  fig.set_title(title);
  Range t{0.0, 1.0};
  if (t_range) {
    t = *t_range;
  } else {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const TimePanel& p : panels) {
      for (const Series& s : p.series) {
        if (s.t_s.empty()) continue;
        lo = std::min(lo, s.t_s.front());
        hi = std::max(hi, s.t_s.back());
      }
    }
    if (lo < hi) t = {lo, hi};
  }
  for (std::size_t i = 0; i < panels.size(); ++i) {
    Axes& ax = fig.axes(static_cast<int>(i), 0);
    draw_time_panel(ax, panels[i]);
    ax.set_xlim(t.min, t.max);
  }
  return fig;
}

}  // namespace biped::plot
