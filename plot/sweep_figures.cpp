#include "plot/sweep_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <utility>

#include "base/input_error.h"

namespace biped::plot {

namespace {

/// Relative tolerance under which two phases / heights count as the same value.
constexpr double kSameValue = 1e-9;
/// Tolerance on the interval bounds around successes / trials.
constexpr double kBoundTol = 1e-9;

/// Red (all fell) -> orange -> pale yellow (half) -> light green -> green (all walked), in %.
ColorRamp walked_ramp() {
  ColorRamp r;
  r.min = 0.0;
  r.max = 100.0;
  r.colors = {{215, 48, 39}, {252, 141, 89}, {255, 255, 191}, {145, 207, 96}, {26, 152, 80}};
  return r;
}

/// Text colour that reads on a fill: white on dark fills, near-black on light ones.
Color ink_on(const Color& fill) { return luminance(fill) < 140.0 ? Color{255, 255, 255} : Color{25, 25, 25}; }

/// `v` with `decimals` decimals ("-0" printed as "0").
std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

/// The fewest decimals (at most 3) that print every value of `v` exactly (to 1e-6).
int decimals_for(const std::vector<double>& v) {
  for (int d = 0; d < 3; ++d) {
    const double k = std::pow(10.0, d);
    bool exact = true;
    for (double x : v) exact = exact && std::abs(std::round(x * k) / k - x) < 1e-6;
    if (exact) return d;
  }
  return 3;
}

/// A percentage for labels: integer when whole, else one decimal.
std::string percent(double fraction) {
  const double p = std::round(1000.0 * fraction) / 10.0;
  return fixed(p, p == std::round(p) ? 0 : 1);
}

/// The distinct values of `v`, increasing (values closer than kSameValue relative are merged).
std::vector<double> distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x - out.back() > kSameValue * std::max(1.0, std::abs(x))) out.push_back(x);
  return out;
}

/// Index of the distinct value `x` belongs to (the nearest one).
std::size_t index_in(const std::vector<double>& d, double x) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < d.size(); ++i)
    if (std::abs(d[i] - x) < std::abs(d[best] - x)) best = i;
  return best;
}

/// Cell edges around distinct values: midpoints inside, the outer cells as wide as their
/// neighbour's spacing; a single value gets +- half_single.
std::vector<double> edges_of(const std::vector<double>& d, double half_single) {
  std::vector<double> e(d.size() + 1);
  if (d.size() == 1) {
    e[0] = d[0] - half_single;
    e[1] = d[0] + half_single;
    return e;
  }
  for (std::size_t i = 1; i < d.size(); ++i) e[i] = 0.5 * (d[i - 1] + d[i]);
  e.front() = d.front() - 0.5 * (d[1] - d[0]);
  e.back() = d.back() + 0.5 * (d.back() - d[d.size() - 2]);
  return e;
}

/// Ticks at the values (every k-th when there are more than max_ticks), labelled with `scale` *
/// value at the decimals they need.
void set_value_ticks(Axes& ax, bool x_axis, const std::vector<double>& d, double scale,
                     std::size_t max_ticks) {
  std::vector<double> shown;
  const std::size_t every = (d.size() + max_ticks - 1) / max_ticks;
  for (std::size_t i = 0; i < d.size(); i += every) shown.push_back(d[i] * scale);
  const int dec = decimals_for(shown);
  std::vector<std::string> labels;
  for (double v : shown) labels.push_back(fixed(v, dec));
  if (x_axis) {
    ax.set_xticks(shown, labels);
  } else {
    ax.set_yticks(shown, labels);
  }
}

[[noreturn]] void bad_cell(std::size_t p, const PhaseMapPanel& panel, std::size_t c,
                           const std::string& what) {
  std::ostringstream os;
  os << "plot: phase_map_figure: panel " << p << " ('" << panel.title << "') cell " << c << ": " << what;
  throw InputError(os.str());
}

void validate_panels(const std::vector<PhaseMapPanel>& panels) {
  if (panels.empty()) throw InputError("plot: phase_map_figure needs at least one panel");
  if (panels.size() > 4) {
    throw InputError("plot: phase_map_figure draws at most 4 panels side by side, got " +
                     std::to_string(panels.size()));
  }
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const PhaseMapPanel& panel = panels[p];
    if (panel.cells.empty()) {
      throw InputError("plot: phase_map_figure: panel " + std::to_string(p) + " ('" + panel.title +
                       "') has no cells");
    }
    for (std::size_t c = 0; c < panel.cells.size(); ++c) {
      const PhaseMapCell& cell = panel.cells[c];
      std::ostringstream os;
      if (!std::isfinite(cell.height_m)) {
        os << "height_m = " << cell.height_m << " is not finite";
      } else if (!(cell.phase >= 0.0 && cell.phase <= 1.0)) {
        os << "phase = " << cell.phase << " is outside [0, 1] (fraction of single support)";
      } else if (cell.total <= 0) {
        os << "total = " << cell.total << " must be > 0";
      } else if (cell.walked < 0 || cell.walked > cell.total) {
        os << "walked = " << cell.walked << " is outside [0, total = " << cell.total << "]";
      }
      if (!os.str().empty()) bad_cell(p, panel, c, os.str());
    }
  }
}

/// Walked and total of one (height, phase) pair of a panel.
struct Count {
  int walked = 0;
  int total = 0;
};

}  // namespace

Figure phase_map_figure(const std::vector<PhaseMapPanel>& panels, const std::string& title) {
  validate_panels(panels);
  // Per panel: its distinct values and cell edges; the limits are the union over panels.
  std::vector<std::vector<double>> phases, heights;
  double x0 = 1.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  std::size_t max_phases = 0, max_heights = 0, max_title = 0;
  std::vector<std::string> titles;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    std::vector<double> ph, hh;
    for (const PhaseMapCell& c : panels[p].cells) {
      ph.push_back(c.phase);
      hh.push_back(c.height_m);
    }
    phases.push_back(distinct(ph));
    heights.push_back(distinct(hh));
    std::vector<double> xe = edges_of(phases.back(), 0.05);
    const std::vector<double> ye = edges_of(heights.back(), 0.005);
    x0 = p == 0 ? std::max(0.0, xe.front()) : std::min(x0, std::max(0.0, xe.front()));
    x1 = p == 0 ? std::min(1.0, xe.back()) : std::max(x1, std::min(1.0, xe.back()));
    y0 = p == 0 ? ye.front() : std::min(y0, ye.front());
    y1 = p == 0 ? ye.back() : std::max(y1, ye.back());
    max_phases = std::max(max_phases, phases.back().size());
    max_heights = std::max(max_heights, heights.back().size());
    int walked = 0, total = 0;
    for (const PhaseMapCell& c : panels[p].cells) {
      walked += c.walked;
      total += c.total;
    }
    std::ostringstream t;
    if (!panels[p].title.empty()) t << panels[p].title << ": ";
    t << walked << "/" << total << " walked (" << percent(static_cast<double>(walked) / total) << " %)";
    titles.push_back(t.str());
    max_title = std::max(max_title, titles.back().size());
  }
  const int n = static_cast<int>(panels.size());
  FigureOptions opt;
  opt.font_scale = 1.1;
  // Wide enough for the cells' labels and for the panel titles (about 12.5 px per character of
  // the bold title font at scale 1) not to run into each other.
  const int panel_w =
      std::max({520, 100 + 64 * static_cast<int>(max_phases),
                140 + static_cast<int>(12.5 * opt.font_scale * static_cast<double>(max_title))});
  // At most two panels side by side (three or four make a 2 x 2 grid that fits a page).
  const int cols = std::min(n, 2), rows = (n + 1) / 2;
  opt.width_px = std::clamp(cols * panel_w + 160, 1200, 10000);
  opt.height_px = std::clamp(rows * (230 + 44 * static_cast<int>(max_heights)), 700, 10000);
  Figure fig(rows, cols, opt);
  fig.set_title(title);
  const ColorRamp ramp = walked_ramp();
  fig.set_colorbar(ramp, "walked", "%");
  for (std::size_t p = 0; p < panels.size(); ++p) {
    std::map<std::pair<std::size_t, std::size_t>, Count> counts;  // (height, phase) index
    for (const PhaseMapCell& c : panels[p].cells) {
      Count& k = counts[{index_in(heights[p], c.height_m), index_in(phases[p], c.phase)}];
      k.walked += c.walked;
      k.total += c.total;
    }
    Axes& ax = fig.axes(static_cast<int>(p) / 2, static_cast<int>(p) % 2);
    ax.set_title(titles[p]);
    ax.set_xlabel("collision phase", "fraction of single support");
    ax.set_ylabel("block height", "cm");
    ax.set_grid(false);
    ax.set_legend(LegendLocation::kNone);
    ax.set_xlim(x0, x1);
    ax.set_ylim(100.0 * y0, 100.0 * y1);
    set_value_ticks(ax, true, phases[p], 1.0, 12);
    set_value_ticks(ax, false, heights[p], 100.0, 16);
    std::vector<double> xe = edges_of(phases[p], 0.05);
    for (double& e : xe) e = std::clamp(e, 0.0, 1.0);
    const std::vector<double> ye = edges_of(heights[p], 0.005);
    for (std::size_t ih = 0; ih < heights[p].size(); ++ih) {
      for (std::size_t ip = 0; ip < phases[p].size(); ++ip) {
        const auto it = counts.find({ih, ip});
        const bool run = it != counts.end();
        const Color fill = run ? ramp.at(100.0 * it->second.walked / it->second.total) : Color{228, 228, 228};
        ax.rectangle(xe[ip], 100.0 * ye[ih], xe[ip + 1], 100.0 * ye[ih + 1], "", fill, 1.0,
                     Color{255, 255, 255});
        ax.text(0.5 * (xe[ip] + xe[ip + 1]), 50.0 * (ye[ih] + ye[ih + 1]),
                run ? std::to_string(it->second.walked) + "/" + std::to_string(it->second.total) : "none",
                run ? ink_on(fill) : Color{120, 120, 120}, HAlign::kCenter, VAlign::kCenter);
      }
    }
  }
  return fig;
}

Figure rate_figure(const std::vector<RateInterval>& rates, const std::string& title) {
  if (rates.empty()) throw InputError("plot: rate_figure needs at least one rate");
  std::size_t longest = 0;
  for (std::size_t i = 0; i < rates.size(); ++i) {
    const RateInterval& r = rates[i];
    std::ostringstream os;
    if (r.trials <= 0) {
      os << "trials = " << r.trials << " must be > 0";
    } else if (r.successes < 0 || r.successes > r.trials) {
      os << "successes = " << r.successes << " is outside [0, trials = " << r.trials << "]";
    } else if (!(std::isfinite(r.low) && std::isfinite(r.high) && r.low >= 0.0 && r.high <= 1.0)) {
      os << "interval [" << r.low << ", " << r.high << "] must be finite fractions in [0, 1]";
    } else {
      const double rate = static_cast<double>(r.successes) / r.trials;
      if (!(r.low <= rate + kBoundTol && rate <= r.high + kBoundTol)) {
        os << "interval [" << r.low << ", " << r.high << "] does not contain the rate " << r.successes << "/"
           << r.trials << " = " << rate;
      }
    }
    if (!os.str().empty()) {
      throw InputError("plot: rate_figure: rate " + std::to_string(i) + " ('" + r.label + "'): " + os.str());
    }
  }
  // Row labels: "label   k/n (p %)"; row i from the top at y = n - 1 - i (tick values increase,
  // so the labels go bottom up).
  const int n = static_cast<int>(rates.size());
  std::vector<double> rows;
  std::vector<std::string> labels;
  for (int y = 0; y < n; ++y) {
    const RateInterval& r = rates[static_cast<std::size_t>(n - 1 - y)];
    rows.push_back(y);
    labels.push_back((r.label.empty() ? "" : r.label + "   ") + std::to_string(r.successes) + "/" +
                     std::to_string(r.trials) + " (" + percent(static_cast<double>(r.successes) / r.trials) +
                     " %)");
    longest = std::max(longest, labels.back().size());
  }
  FigureOptions opt;
  opt.font_scale = 1.1;
  // About 800 px for the bars right of the labels (tick font: about 8.6 px per character at scale 1).
  opt.width_px =
      std::clamp(900 + static_cast<int>(8.6 * opt.font_scale * static_cast<double>(longest)), 1200, 10000);
  opt.height_px = std::clamp(230 + 44 * n, 460, 10000);  // rows of 44 px (bars of 26 px), fewer grow
  Figure fig(1, 1, opt);
  fig.set_title(title);
  Axes& ax = fig.axes(0, 0);
  ax.set_xlabel("rate (successes / trials)", "%");
  ax.set_xlim(0.0, 104.0);
  ax.set_ylim(-0.6, n - 0.4);
  ax.set_legend(LegendLocation::kBelow);
  ax.set_xticks({0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100},
                {"0", "10", "20", "30", "40", "50", "60", "70", "80", "90", "100"});
  ax.set_yticks(rows, labels);
  SeriesStyle whisker;
  whisker.color = {20, 20, 20};
  whisker.width_px = 2.0;
  const double bar_half = 0.3, cap_half = 0.16;
  for (int i = 0; i < n; ++i) {
    const RateInterval& r = rates[static_cast<std::size_t>(i)];
    const double y = n - 1 - i;
    const double pct = 100.0 * r.successes / r.trials;
    ax.rectangle(0.0, y - bar_half, pct, y + bar_half, i == 0 ? "rate" : "", {158, 192, 225}, 1.0,
                 Color{70, 110, 160});
  }
  for (int i = 0; i < n; ++i) {
    const RateInterval& r = rates[static_cast<std::size_t>(i)];
    const double y = n - 1 - i;
    const double lo = 100.0 * r.low, hi = 100.0 * r.high;
    ax.plot({lo, hi}, {y, y}, i == 0 ? "95 % interval" : "", whisker);
    ax.plot({lo, lo}, {y - cap_half, y + cap_half}, "", whisker);
    ax.plot({hi, hi}, {y - cap_half, y + cap_half}, "", whisker);
  }
  return fig;
}

}  // namespace biped::plot
