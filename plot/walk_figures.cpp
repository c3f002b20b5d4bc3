#include "plot/walk_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <ostream>
#include <set>
#include <sstream>

#include <Eigen/Geometry>

#include "app/scenario.h"
#include "plot/series.h"
#include "plot/walk_scene.h"
#include "base/input_error.h"
#include "robot/urdf_loader.h"

namespace biped::plot {

namespace {

using namespace scene;  // NOLINT(google-build-using-namespace): the shared drawing pieces

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Legend suffix naming the run in overlays ("" for a single run).
std::string run_suffix(const std::vector<WalkLog>& runs, std::size_t r) {
  return runs.size() > 1 ? " - " + runs[r].label : "";
}

/// The style of quantity q of run r: the single-run style, or overlay_style in comparisons.
SeriesStyle run_style(const std::vector<WalkLog>& runs, std::size_t r, std::size_t q, const SeriesStyle& single) {
  if (runs.size() == 1) return single;
  SeriesStyle s = overlay_style(q, r);
  s.width_px = single.width_px;
  return s;
}

Series series_of(const ChannelData& c, const std::string& field, std::size_t index, const std::string& name,
                 const std::string& unit) {
  Series s;
  s.name = name;
  s.unit = unit;
  s.t_s = c.t_s;
  s.v = c.column(field, index);
  return s;
}

/// Replaces values where `valid` is 0 by NaN.
void mask_invalid(Series& s, const std::vector<double>& valid) {
  for (std::size_t i = 0; i < s.v.size() && i < valid.size(); ++i)
    if (valid[i] == 0.0) s.v[i] = kNaN;
}

/// Time range covered by the runs' channel `topic` (union).
Range time_range(const std::vector<WalkLog>& runs, const std::string& topic) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const WalkLog& r : runs) {
    const ChannelData& c = r.channel(topic);
    lo = std::min(lo, c.t_s.front());
    hi = std::max(hi, c.t_s.back());
  }
  if (!(lo < hi)) return {lo, lo + 1.0};
  return {lo, hi};
}

/// Single support phases per swing foot (from /controller phase and swing_foot).
std::vector<TimeSpan> single_support_spans(const ChannelData& tel, const std::string& suffix) {
  std::vector<TimeSpan> spans;
  const std::vector<double> phase = tel.column("phase");
  const std::vector<double> swing = tel.column("swing_foot");
  const double dt = tel.size() > 1 ? tel.t_s[1] - tel.t_s[0] : 0.005;
  std::size_t i = 0;
  while (i < phase.size()) {
    if (phase[i] != 2.0 || (swing[i] != 0.0 && swing[i] != 1.0)) {
      ++i;
      continue;
    }
    const double foot = swing[i];
    std::size_t j = i;
    while (j + 1 < phase.size() && phase[j + 1] == 2.0 && swing[j + 1] == foot) ++j;
    TimeSpan s;
    s.t0_s = tel.t_s[i];
    s.t1_s = tel.t_s[j] + dt;
    const bool right = foot == 0.0;
    s.name = std::string(right ? "single support, right foot swings" : "single support, left foot swings") + suffix;
    s.color = right ? kRightSpan : kLeftSpan;
    s.alpha = right ? 0.12 : 0.22;  // different grey levels too
    spans.push_back(s);
    i = j + 1;
  }
  return spans;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// detection or release), split by unit: forces (_n) and displacements (_m).
struct Thresholds {
  bool any_reactive_key = false;
  std::vector<std::pair<std::string, double>> force_n;
  std::vector<std::pair<std::string, double>> displacement_m;
};

Thresholds thresholds_of(const WalkLog& log) {
  Thresholds t;
  const auto rec = log.metadata.find("params");
  if (rec == log.metadata.end()) return t;
  const std::string prefix = "controller.reactive.";
  for (const auto& [key, value] : rec->second) {
    if (key.compare(0, prefix.size(), prefix) != 0) continue;
    t.any_reactive_key = true;
    const bool named = key.find("detect") != std::string::npos || key.find("release") != std::string::npos ||
                       key.find("threshold") != std::string::npos;
    if (!named) continue;
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || !std::isfinite(v)) continue;
    const std::string name = key.substr(prefix.size());
    auto ends = [&](const char* s) {
      const std::string e(s);
      return name.size() >= e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0;
    };
    if (ends("_n")) t.force_n.push_back({name, v});
    if (ends("_m")) t.displacement_m.push_back({name, v});
  }
  return t;
}

template <class F>
void require(const WalkLog& run, F check) {
  try {
    check();
  } catch (const MissingData& e) {
    throw MissingData(e.missing(), run.label);
  }
}

FigureOptions figure_options(const WalkFigureOptions& o, int height_px) {
  o.validate();
  FigureOptions f;
  f.width_px = o.width_px;
  f.height_px = std::max(720, height_px);
  f.font_scale = o.font_scale;
  return f;
}

std::string figure_title(const std::vector<WalkLog>& runs, const std::string& what) {
  if (runs.size() == 1) return what + ": " + runs[0].label;
  std::string s = what + ": ";
  for (std::size_t r = 0; r < runs.size(); ++r) s += (r ? " vs " : "") + runs[r].label;
  return s;
}

}  // namespace

void WalkFigureOptions::validate() const {
  if (!(width_px >= 1280 && width_px <= 10000)) {
    throw InputError("plot: WalkFigureOptions.width_px = " + std::to_string(width_px) + " is outside [1280, 10000]");
  }
  if (!(font_scale >= 0.5 && font_scale <= 4.0)) {
    throw InputError("plot: WalkFigureOptions.font_scale = " + fmt(font_scale, 3) + " is outside [0.5, 4]");
  }
}

const std::vector<std::string>& walk_figure_files() {
  static const std::vector<std::string> kFiles{"cog_zmp.png", "sole_xz.png", "footprints.png", "contact.png",
                                               "snapshots.png"};
  return kFiles;
}

// ---------------------------------------------------------------------------------------------
// cog_zmp.png

Figure cog_zmp_figure(const std::vector<WalkLog>& runs, const WalkFigureOptions& options) {
  if (runs.empty()) throw InputError("plot: cog_zmp_figure needs at least one run");
  for (const WalkLog& r : runs) require(r, [&] { r.channel("/controller").field("ref_cog_m"); });
  const Range t = time_range(runs, "/controller");
  std::vector<TimePanel> panels(2);
  for (int a = 0; a < 2; ++a) {
    TimePanel& p = panels[static_cast<std::size_t>(a)];
    const std::string ax = a == 0 ? "x" : "y";
    p.title = std::string("COG and ZMP ") + ax + (a == 0 ? " (forward)" : " (lateral)") +
              ", support polygon bounds shaded";
    p.y_label = ax;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const ChannelData& tel = runs[r].channel("/controller");
      const std::string sfx = run_suffix(runs, r);
      const auto ua = static_cast<std::size_t>(a);
      if (r == 0) {
        TimeBand band;
        band.low = series_of(tel, "support_min_m", ua, "support min", "m");
        band.high = series_of(tel, "support_max_m", ua, "support max", "m");
        band.name = "support polygon bounds" + sfx;
        band.color = {150, 150, 150};
        band.alpha = 0.28;
        p.bands.push_back(band);
        p.spans = single_support_spans(tel, sfx);
      }
      Series meas_zmp = series_of(tel, "measured_zmp_m", ua, "measured ZMP (force sensors)" + sfx, "m");
      if (tel.has("measured_zmp_valid")) mask_invalid(meas_zmp, tel.column("measured_zmp_valid"));
      if (runs.size() == 1) {
        p.series.push_back(series_of(tel, "ideal_cog_m", ua, "ideal COG", "m"));
        p.styles.push_back(style(kCog, LineStyle::kDotted, 2.5));
        p.series.push_back(series_of(tel, "ref_cog_m", ua, "reference COG", "m"));
        p.styles.push_back(style(kCog, LineStyle::kDashed, 2.0));
        p.series.push_back(series_of(tel, "measured_cog_m", ua, "measured COG", "m"));
        p.styles.push_back(style(kCog, LineStyle::kSolid, 2.0));
        p.series.push_back(series_of(tel, "ideal_zmp_m", ua, "ideal ZMP", "m"));
        p.styles.push_back(style(kZmp, LineStyle::kDotted, 2.5));
        p.series.push_back(series_of(tel, "ref_zmp_m", ua, "reference ZMP", "m"));
        p.styles.push_back(style(kZmp, LineStyle::kDashed, 2.0));
        p.series.push_back(series_of(tel, "desired_zmp_m", ua, "desired ZMP (stabilizer)", "m"));
        p.styles.push_back(style(kDesired, LineStyle::kDashDot, 1.5));
        p.series.push_back(meas_zmp);
        p.styles.push_back(style(kZmp, LineStyle::kSolid, 1.0));
        if (runs[r].has_channel("/truth")) {
          const ChannelData& tr = runs[r].channel("/truth");
          if (tr.has("zmp_m")) {
            p.series.push_back(series_of(tr, "zmp_m", ua, "true ZMP (simulator)", "m"));
            p.styles.push_back(style(kTrueZmp, LineStyle::kSolid, 1.0));
          }
        }
      } else {
        p.series.push_back(series_of(tel, "measured_cog_m", ua, "measured COG" + sfx, "m"));
        p.styles.push_back(run_style(runs, r, 0, style(kCog, LineStyle::kSolid, 2.0)));
        p.series.push_back(series_of(tel, "ref_zmp_m", ua, "reference ZMP" + sfx, "m"));
        p.styles.push_back(run_style(runs, r, 2, style(kZmp, LineStyle::kDashed, 2.0)));
        meas_zmp.name = "measured ZMP" + sfx;
        p.series.push_back(meas_zmp);
        p.styles.push_back(run_style(runs, r, 1, style(kZmp, LineStyle::kSolid, 1.0)));
      }
    }
  }
  Figure fig = time_figure(panels, figure_title(runs, "COG and ZMP against time"), figure_options(options, 1200), t);
  fig.axes(0, 0).set_legend(LegendLocation::kNone);
  fig.axes(1, 0).set_legend(LegendLocation::kBelow);
  return fig;
}

// ---------------------------------------------------------------------------------------------
// sole_xz.png

Figure sole_xz_figure(const std::vector<WalkLog>& runs, const WalkFigureOptions& options) {
  if (runs.empty()) throw InputError("plot: sole_xz_figure needs at least one run");
  for (const WalkLog& r : runs) {
    require(r, [&] {
      r.channel("/truth").field("right_sole_pose");
      r.channel("/truth").field("left_sole_pose");
      r.channel("/controller").field("sole_target_m");
      r.events();
    });
  }
  Figure fig(2, 1, figure_options(options, 1000));
  fig.set_title(figure_title(runs, "Sole trajectories in the x-z plane"));
  // Common x range over both feet and all runs.
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
  for (const WalkLog& r : runs) {
    const ChannelData& tr = r.channel("/truth");
    for (int f = 0; f < 2; ++f)
      for (double x : tr.column(pose_field(f), 0))
        if (std::isfinite(x)) {
          x0 = std::min(x0, x);
          x1 = std::max(x1, x);
        }
  }
  const double pad = 0.03 * std::max(0.1, x1 - x0) + 0.12;
  x0 -= pad;
  x1 += pad;
  for (int f = 0; f < 2; ++f) {
    Axes& ax = fig.axes(f, 0);
    ax.set_title(std::string(foot_word(f)) + " sole (x-z, vertical scale exaggerated)");
    ax.set_xlabel("x (forward)", "m");
    ax.set_ylabel("z (up)", "m");
    ax.set_xlim(x0, x1);
    double zmax = 0.0;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      for (double z : runs[r].channel("/truth").column(pose_field(f), 2))
        if (std::isfinite(z)) zmax = std::max(zmax, z);
    }
    // Terrain under this foot (at its median lateral position), for each run whose terrain differs.
    std::vector<app::Terrain> drawn;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      std::string why;
      const double y = median(runs[r].channel("/truth").column(pose_field(f), 1));
      const std::optional<app::Terrain> terrain = terrain_of(runs[r], &why);
      if (!terrain) {
        if (r == 0) ax.hline(0.0, "floor z = 0 (" + why + ")", style(kTerrainEdge, LineStyle::kSolid, 2.0));
        continue;
      }
      if (std::find(drawn.begin(), drawn.end(), *terrain) != drawn.end()) continue;
      drawn.push_back(*terrain);
      std::vector<double> xs, zs;
      terrain_profile(*terrain, y, x0, x1, xs, zs);
      for (double z : zs) zmax = std::max(zmax, z);
      const std::string name = "terrain at y = " + fmt(y, 3) + " m" + run_suffix(runs, r);
      if (drawn.size() == 1) {
        draw_profile(ax, xs, zs, -0.012, name);
      } else {
        ax.plot(xs, zs, name, run_style(runs, r, 7, style(kTerrainEdge, LineStyle::kSolid, 2.0)));
      }
    }
    ax.set_ylim(-0.012, std::max(0.04, zmax * 1.25 + 0.01));
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const WalkLog& run = runs[r];
      const std::string sfx = run_suffix(runs, r);
      const ChannelData& tr = run.channel("/truth");
      const ChannelData& tel = run.channel("/controller");
      const auto uf = static_cast<std::size_t>(f);
      if (runs.size() == 1) {
        if (tel.has("sole_command_m")) {
          ax.plot(tel.column("sole_command_m", 3 * uf), tel.column("sole_command_m", 3 * uf + 2),
                  "commanded sole (swing trajectory to IK)", style(kDesired, LineStyle::kDotted, 2.5));
        }
      }
      ax.plot(tr.column(pose_field(f), 0), tr.column(pose_field(f), 2), "actual sole (truth)" + sfx,
              run_style(runs, r, 0, style(kCog, LineStyle::kSolid, 2.0)));
      // Landing points.
      std::vector<double> plx, plz, ulx, ulz, alx, alz, hx, hz;
      std::optional<std::array<double, 3>> planned;
      for (const LoggedEvent& e : run.events()) {
        if (e.foot != f) continue;
        if (e.kind == kLiftOff) planned = e.target_m;
        if (e.kind == kHorizontalContact) {
          const std::size_t i = tr.nearest(e.t_s);
          hx.push_back(tr.at(pose_field(f), i, 0));
          hz.push_back(tr.at(pose_field(f), i, 2));
        }
        if (!is_landing(e.kind)) continue;
        const std::array<double, 3> plan = planned ? *planned : e.target_m;
        plx.push_back(plan[0]);
        plz.push_back(plan[2]);
        if (std::hypot(e.target_m[0] - plan[0], e.target_m[2] - plan[2]) > 1e-3) {
          ulx.push_back(e.target_m[0]);
          ulz.push_back(e.target_m[2]);
        }
        const std::size_t i = tr.nearest(e.t_s);
        alx.push_back(tr.at(pose_field(f), i, 0));
        alz.push_back(tr.at(pose_field(f), i, 2));
        planned.reset();
      }
      const bool single = runs.size() == 1;
      const Color pc = single ? Color{0, 0, 0} : overlay_style(3, r).color;
      SeriesStyle sq = marker_style(pc, Marker::kSquare, 13.0);
      SeriesStyle ci = marker_style(single ? kCog : overlay_style(0, r).color, r == 0 ? Marker::kCircle : Marker::kTriangle, 9.0, 2.5);
      ax.scatter(plx, plz, "planned landing (target at lift-off)" + sfx, sq);
      if (!ulx.empty()) ax.scatter(ulx, ulz, "updated landing target" + sfx, marker_style({120, 0, 140}, Marker::kTriangle, 13.0));
      ax.scatter(alx, alz, "actual landing (truth)" + sfx, ci);
      if (!hx.empty()) ax.scatter(hx, hz, "horizontal contact detected" + sfx, marker_style({190, 0, 0}, Marker::kCross, 14.0, 2.5));
    }
  }
  return fig;
}

// ---------------------------------------------------------------------------------------------
// footprints.png

Figure footprints_figure(const std::vector<WalkLog>& runs, const WalkFigureOptions& options) {
  if (runs.empty()) throw InputError("plot: footprints_figure needs at least one run");
  for (const WalkLog& r : runs) {
    require(r, [&] {
      r.channel("/truth").field("right_sole_pose");
      r.channel("/truth").field("left_sole_pose");
      r.channel("/controller").field("measured_cog_m");
      r.events();
    });
  }
  Figure fig(1, 1, figure_options(options, 760));
  fig.set_title(figure_title(runs, "Footprints, top view"));
  Axes& ax = fig.axes(0, 0);
  ax.set_xlabel("x (forward)", "m");
  ax.set_ylabel("y (left)", "m");
  ax.set_equal_aspect(true);
  ax.set_title("planned and actual footprints, terrain tiles coloured by height, COG and ZMP paths");
  // Terrain tiles (of the first run whose scenario loads).
  std::string why;
  std::optional<app::Terrain> terrain;
  for (const WalkLog& r : runs) {
    terrain = terrain_of(r, &why);
    if (terrain) break;
  }
  if (terrain && !terrain->tiles.empty()) {
    double hmin = std::numeric_limits<double>::infinity(), hmax = -hmin;
    for (const app::TerrainTile& t : terrain->tiles)
      for (double h : t.corner_heights_m) {
        hmin = std::min(hmin, h);
        hmax = std::max(hmax, h);
      }
    hmin = std::min(hmin, 0.0);
    if (!(hmax > hmin)) hmax = hmin + 0.01;
    const ColorScale scale{hmin, hmax, Colormap::kHeight};
    bool first = true;
    for (const app::TerrainTile& t : terrain->tiles) {
      const double mean = 0.25 * (t.corner_heights_m[0] + t.corner_heights_m[1] + t.corner_heights_m[2] + t.corner_heights_m[3]);
      const double h = 0.5 * t.size_m;
      ax.rectangle(t.center_xy_m[0] - h, t.center_xy_m[1] - h, t.center_xy_m[0] + h, t.center_xy_m[1] + h,
                   first ? "terrain tile (colour: mean height)" : "", scale.at(mean), 0.85, Color{60, 60, 60});
      const bool sloped = t.corner_heights_m[0] != t.corner_heights_m[1] || t.corner_heights_m[1] != t.corner_heights_m[2] ||
                          t.corner_heights_m[2] != t.corner_heights_m[3];
      ax.text(t.center_xy_m[0] - h + 0.01, t.center_xy_m[1] + h - 0.03,
              fmt(mean * 100.0, 1) + " cm" + (sloped ? " (sloped)" : ""), luminance(scale.at(mean)) < 110 ? Color{255, 255, 255} : Color{0, 0, 0});
      first = false;
    }
    ax.colorbar(scale, "terrain height", "m");
  } else if (!terrain) {
    ax.hline(kNaN, why, style({150, 150, 150}, LineStyle::kSolid));
  }
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const WalkLog& run = runs[r];
    const std::string sfx = run_suffix(runs, r);
    const ChannelData& tr = run.channel("/truth");
    const ChannelData& tel = run.channel("/controller");
    const auto [hl, hw] = sole_half_size(run);
    const std::vector<LoggedEvent> events = run.events();
    std::vector<double> px, py;
    // Actual footprints: true sole poses at the start and at each landing.
    const Color ac = runs.size() == 1 ? kZmp : overlay_style(3 + r, r).color;
    std::vector<std::pair<int, std::size_t>> stances{{0, 0}, {1, 0}};
    for (const LoggedEvent& e : events)
      if (is_landing(e.kind)) stances.push_back({e.foot, tr.nearest(e.t_s)});
    bool named = false;
    for (const auto& [foot, i] : stances) {
      const char* pf = pose_field(foot);
      const double yaw = yaw_of(tr.at(pf, i, 3), tr.at(pf, i, 4), tr.at(pf, i, 5), tr.at(pf, i, 6));
      footprint(tr.at(pf, i, 0), tr.at(pf, i, 1), yaw, hl, hw, px, py);
      ax.polygon(px, py, named ? "" : "actual footprint (truth at start and landing)" + sfx, ac, r == 0 ? 0.30 : 0.0, ac);
      named = true;
    }
    // Planned footprints: the landing targets at lift-off (first run only in comparisons: the plans agree).
    if (r == 0) {
      bool planned_named = false;
      for (const LoggedEvent& e : events) {
        if (e.kind != kLiftOff) continue;
        footprint(e.target_m[0], e.target_m[1], 0.0, hl, hw, px, py);
        ax.polygon(px, py, planned_named ? "" : "planned footprint (landing target at lift-off)" + sfx, {255, 255, 255}, 0.0,
                   Color{0, 0, 0});
        planned_named = true;
      }
    }
    // COG and ZMP paths.
    if (runs.size() == 1) {
      ax.plot(tel.column("ref_cog_m", 0), tel.column("ref_cog_m", 1), "reference COG", style(kCog, LineStyle::kDashed, 2.0));
      ax.plot(tel.column("measured_cog_m", 0), tel.column("measured_cog_m", 1), "measured COG",
              style(kCog, LineStyle::kSolid, 2.0));
      ax.plot(tel.column("ref_zmp_m", 0), tel.column("ref_zmp_m", 1), "reference ZMP", style(kDesired, LineStyle::kDashDot, 2.0));
      if (tr.has("zmp_m")) {
        ax.plot(tr.column("zmp_m", 0), tr.column("zmp_m", 1), "true ZMP (simulator)", style(kTrueZmp, LineStyle::kSolid, 1.0));
      }
    } else {
      ax.plot(tel.column("measured_cog_m", 0), tel.column("measured_cog_m", 1), "measured COG" + sfx,
              run_style(runs, r, 0, style(kCog, LineStyle::kSolid, 2.0)));
      ax.plot(tel.column("ref_zmp_m", 0), tel.column("ref_zmp_m", 1), "reference ZMP" + sfx,
              run_style(runs, r, 2, style(kDesired, LineStyle::kDashDot, 2.0)));
    }
  }
  return fig;
}

// ---------------------------------------------------------------------------------------------
// contact.png

Figure contact_figure(const std::vector<WalkLog>& runs, const WalkFigureOptions& options) {
  if (runs.empty()) throw InputError("plot: contact_figure needs at least one run");
  for (const WalkLog& r : runs) {
    require(r, [&] {
      r.channel("/sensors").field("right_force_n");
      r.channel("/sensors").field("left_force_n");
      r.channel("/controller").field("admittance_m");
      r.events();
    });
  }
  const Range t = time_range(runs, "/sensors");
  std::vector<TimePanel> panels(3);
  TimePanel& fz = panels[0];
  TimePanel& fh = panels[1];
  TimePanel& xc = panels[2];
  fz.title = "vertical ankle force F_z (detection of vertical contact, eq. 23)";
  fz.y_label = "F_z";
  fh.title = "horizontal ankle forces F_x, F_y (sensor frame)";
  fh.y_label = "force";
  xc.title = "admittance displacement x_c (detection of horizontal collision, eq. 22)";
  xc.y_label = "x_c";
  bool admittance_all_zero = true;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const WalkLog& run = runs[r];
    const std::string sfx = run_suffix(runs, r);
    const ChannelData& s = run.channel("/sensors");
    const ChannelData& tel = run.channel("/controller");
    const bool single = runs.size() == 1;
    for (int f = 0; f < 2; ++f) {
      const std::string fn = f == 0 ? "right_force_n" : "left_force_n";
      const auto uf = static_cast<std::size_t>(f);
      fz.series.push_back(series_of(s, fn, 2, std::string(foot_word(f)) + " ankle F_z (sensor)" + sfx, "N"));
      fz.styles.push_back(run_style(runs, r, uf, style(f == 0 ? kCog : kZmp, LineStyle::kSolid, f == 0 ? 2.0 : 1.5)));
      if (single && tel.has("foot_fz_n")) {
        fz.series.push_back(series_of(tel, "foot_fz_n", uf, std::string(foot_word(f)) + " F_z (controller, world)", "N"));
        fz.styles.push_back(style(f == 0 ? kCog : kZmp, f == 0 ? LineStyle::kDashed : LineStyle::kDotted, 2.0));
      }
      for (std::size_t a = 0; a < 2; ++a) {
        fh.series.push_back(series_of(s, fn, a, std::string(foot_word(f)) + " F_" + "xy"[a] + sfx, "N"));
        const LineStyle ls = a == 0 ? LineStyle::kSolid : LineStyle::kDashed;
        fh.styles.push_back(run_style(runs, r, uf + 2 * a, style(f == 0 ? kCog : kZmp, ls, 1.5)));
      }
      for (std::size_t a = 0; a < 3; ++a) {
        Series x = series_of(tel, "admittance_m", 3 * uf + a, std::string(foot_word(f)) + " x_c " + "xyz"[a] + sfx, "m");
        for (double v : x.v)
          if (v != 0.0) admittance_all_zero = false;
        xc.series.push_back(x);
        static constexpr LineStyle kLs[3] = {LineStyle::kSolid, LineStyle::kDashed, LineStyle::kDotted};
        xc.styles.push_back(run_style(runs, r, uf + 2 * a, style(f == 0 ? kCog : kZmp, kLs[a], 2.0)));
      }
      // Horizontal contact flags (contact_state x or y) shaded.
      if (r == 0 && tel.has("contact_state")) {
        const std::vector<double> cx = tel.column("contact_state", 3 * uf), cy = tel.column("contact_state", 3 * uf + 1);
        std::size_t i = 0;
        while (i < cx.size()) {
          if (cx[i] == 0.0 && cy[i] == 0.0) {
            ++i;
            continue;
          }
          std::size_t j = i;
          while (j + 1 < cx.size() && (cx[j + 1] != 0.0 || cy[j + 1] != 0.0)) ++j;
          TimeSpan sp;
          sp.t0_s = tel.t_s[i];
          sp.t1_s = tel.t_s[j] + 0.005;
          sp.name = std::string(foot_word(f)) + " foot horizontal contact flagged";
          sp.color = f == 0 ? kRightSpan : kLeftSpan;
          sp.alpha = f == 0 ? 0.15 : 0.28;
          xc.spans.push_back(sp);
          fh.spans.push_back(sp);
          i = j + 1;
        }
      }
    }
    // Events: vertical ones on F_z, horizontal ones on F_xy and x_c.
    for (const LoggedEvent& e : run.events()) {
      TimeEvent te{e.t_s, (single ? "" : std::to_string(r + 1) + ":") + event_label(e), event_look(e.kind).color};
      if (e.kind == kHorizontalContact || e.kind == kHorizontalRelease) {
        fh.events.push_back(te);
        xc.events.push_back(te);
      } else {
        fz.events.push_back(te);
      }
    }
  }
  if (admittance_all_zero) {
    xc.thresholds.push_back({kNaN, "x_c is zero throughout: reactive swing control off in this log",
                             style({255, 255, 255}, LineStyle::kNone)});
  }
  // Thresholds of the first run's parameters.
  const Thresholds th = thresholds_of(runs[0]);
  const SeriesStyle detect = style({190, 0, 0}, LineStyle::kDashDot, 1.5);
  const SeriesStyle release = style({190, 90, 90}, LineStyle::kDotted, 2.0);
  auto pick = [&](const std::string& name) { return name.find("release") != std::string::npos ? release : detect; };
  if (th.force_n.empty()) {
    fz.thresholds.push_back({kNaN, th.any_reactive_key ? "no force threshold in controller.reactive.*"
                                                      : "thresholds: log params have no controller.reactive.*",
                             detect});
  }
  for (const auto& [name, v] : th.force_n) fz.thresholds.push_back({v, name + " = " + fmt(v, 1) + " N", pick(name)});
  if (th.displacement_m.empty()) {
    xc.thresholds.push_back({kNaN, th.any_reactive_key ? "no displacement threshold in controller.reactive.*"
                                                      : "thresholds: log params have no controller.reactive.*",
                             detect});
  }
  for (const auto& [name, v] : th.displacement_m) {
    xc.thresholds.push_back({v, name + " = +-" + fmt(v * 1000.0, 1) + " mm", pick(name)});
    xc.thresholds.push_back({-v, "", pick(name)});
  }
  const std::string title = figure_title(runs, runs.size() > 1 ? "Contact detection" : "Contact detection: ankle forces and admittance");
  if (runs.size() > 1) {
    std::string key = "event labels:";
    for (std::size_t r = 0; r < runs.size(); ++r) key += (r ? ", " : " ") + std::to_string(r + 1) + " = " + runs[r].label;
    fz.thresholds.push_back({kNaN, key, style({255, 255, 255}, LineStyle::kNone)});
  }
  Figure fig = time_figure(panels, title, figure_options(options, 1500), t);
  for (int i = 0; i < 3; ++i) fig.axes(i, 0).set_legend(LegendLocation::kBelow);
  return fig;
}

// ---------------------------------------------------------------------------------------------
// snapshots.png

namespace {

/// Robot extent in x and z at a truth row.
void robot_extent(const std::vector<ShapeView>& shapes, double& x0, double& x1, double& z1) {
  for (const ShapeView& v : shapes) {
    for (double x : v.x) {
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
    }
    for (double z : v.z) z1 = std::max(z1, z);
  }
}

void draw_terrain_side(Axes& ax, const WalkLog& run, const ChannelData& tr, double x0, double x1, double z_bottom,
                       const std::string& sfx) {
  std::string why;
  const std::optional<app::Terrain> terrain = terrain_of(run, &why);
  if (!terrain) {
    ax.hline(0.0, "floor z = 0 (" + why + ")", style(kTerrainEdge, LineStyle::kSolid, 2.0));
    return;
  }
  double y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
  for (int f = 0; f < 2; ++f)
    for (double y : tr.column(pose_field(f), 1))
      if (std::isfinite(y)) {
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
  if (!(y0 <= y1)) y0 = y1 = 0.0;
  std::vector<double> xs, zs;
  terrain_silhouette(*terrain, y0 - 0.07, y1 + 0.07, x0, x1, xs, zs);
  draw_profile(ax, xs, zs, z_bottom, "terrain (side silhouette)" + sfx);
}

}  // namespace

std::vector<Figure> snapshot_figures(const std::vector<WalkLog>& runs, const WalkFigureOptions& options) {
  if (runs.empty()) throw InputError("plot: snapshot_figures needs at least one run");
  std::vector<RobotShape> shapes;
  std::vector<RobotModel> models;
  models.reserve(runs.size());
  std::vector<LinkPoses> poses;
  poses.reserve(runs.size());
  for (const WalkLog& r : runs) {
    require(r, [&] {
      r.channel("/truth").field("waist_position_m");
      if (!r.urdf_xml) throw MissingData("attachment robot.urdf");
    });
    models.push_back(parse_urdf(*r.urdf_xml, r.path + " (robot.urdf attachment)"));
    require(r, [&] { poses.emplace_back(r, models.back()); });
    shapes.push_back(robot_shape(models.back()));
  }
  const Range t = time_range(runs, "/truth");
  // Snapshot times: every interval_s, the shortest of a few round intervals over which the
  // walking robot typically moves 0.4 m (so successive snapshots barely overlap), skipping
  // instants where the waist moved less than 0.25 m since the last one drawn (standing still
  // gives one snapshot, not several on top of each other).
  const ChannelData& tr_first = runs[0].channel("/truth");
  auto waist_x_at = [&](double ts) { return tr_first.at("waist_position_m", tr_first.nearest(ts), 0); };
  double interval_s = 5.0;
  for (double cand : {0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0}) {
    std::vector<double> moves;
    for (double ts = t.min; ts + cand <= t.max + 1e-9; ts += cand) {
      const double d = std::fabs(waist_x_at(ts + cand) - waist_x_at(ts));
      if (d > 0.05) moves.push_back(d);
    }
    if (moves.empty() || median(moves) >= 0.4) {
      interval_s = cand;
      break;
    }
  }
  std::vector<double> times;
  {
    double last_x = kNaN;
    for (int k = 0;; ++k) {
      const double ts = t.min + k * interval_s;
      if (ts > t.max + 1e-9) break;
      const double x = waist_x_at(ts);
      if (std::isfinite(last_x) && std::fabs(x - last_x) < 0.25) continue;
      times.push_back(ts);
      last_x = x;
    }
    if (times.empty()) times.push_back(t.min);
  }
  // Common x range over all snapshots of all runs.
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, z1 = 0.0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const ChannelData& tr = runs[r].channel("/truth");
    for (double ts : times) robot_extent(robot_at(shapes[r], poses[r], tr.t_s[tr.nearest(ts)]), x0, x1, z1);
  }
  x0 -= 0.15;
  x1 += 0.15;
  const double z_bottom = -0.14, z_top = z1 + 0.25;
  std::vector<Figure> parts;
  const int strip_h = static_cast<int>(std::lround(options.width_px * (z_top - z_bottom) / (x1 - x0))) + 170;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const WalkLog& run = runs[r];
    const ChannelData& tr = run.channel("/truth");
    FigureOptions fo = figure_options(options, 0);
    fo.height_px = std::clamp(strip_h, 360, 2400);
    if (runs.size() == 1) fo.height_px = std::max(fo.height_px, 720);
    parts.emplace_back(1, 1, fo);
    Figure& fig = parts.back();
    if (r == 0) fig.set_title(figure_title(runs, "Snapshots, side view (robot's right side)"));
    Axes& ax = fig.axes(0, 0);
    ax.set_title((runs.size() > 1 ? run.label + ": " : std::string()) + "every " + fmt(interval_s, 1) +
                 " s while the robot moves (time under each snapshot)");
    ax.set_xlabel("x (forward)", "m");
    ax.set_ylabel("z (up)", "m");
    ax.set_xlim(x0, x1);
    ax.set_ylim(z_bottom, z_top);
    ax.set_equal_aspect(true);
    draw_terrain_side(ax, run, tr, x0, x1, z_bottom + 0.09, "");
    for (std::size_t k = 0; k < times.size(); ++k) {
      const std::size_t row = tr.nearest(times[k]);
      const double wy = tr.at("waist_position_m", row, 1);
      const auto shapes_now = robot_at(shapes[r], poses[r], tr.t_s[row]);
      draw_robot(ax, shapes_now, wy, static_cast<int>(k % 2), false, {30, 30, 30}, k == 0, "");
      const double wx = tr.at("waist_position_m", row, 0);
      ax.text(wx - 0.08, k % 2 ? z_bottom + 0.015 : z_bottom + 0.055, fmt(tr.t_s[row], 1) + " s");
    }
  }
  // Close-ups at the first run's contact events: reactive events first, then landings, then lift-offs.
  std::vector<LoggedEvent> chosen;
  if (runs[0].channels.count("/events") != 0) {
    const std::vector<LoggedEvent> ev = runs[0].events();
    for (const std::vector<int>& group : std::vector<std::vector<int>>{{kHorizontalContact, kEarlyLanding, kLateLanding, kHorizontalRelease},
                                                                       {kLanding},
                                                                       {kLiftOff}}) {
      for (const LoggedEvent& e : ev) {
        if (chosen.size() >= 12) break;
        if (std::find(group.begin(), group.end(), e.kind) != group.end()) chosen.push_back(e);
      }
    }
    std::stable_sort(chosen.begin(), chosen.end(), [](const LoggedEvent& a, const LoggedEvent& b) { return a.t_s < b.t_s; });
  }
  if (!chosen.empty()) {
    const int n = static_cast<int>(chosen.size());
    const int cols = std::min(n, 4);
    const int rows = (n + cols - 1) / cols;
    // Lower body, x in [-0.4, 0.4] m around the event foot, z in [-0.05, 0.75] m: the row
    // height gives the boxes that aspect.
    const double cz0 = -0.05, cz1 = 0.75, half_x = 0.4;
    const double box_w = options.width_px / static_cast<double>(cols) - 125.0 * options.font_scale;
    const int row_h = static_cast<int>(std::lround(box_w * (cz1 - cz0) / (2 * half_x) + 115.0 * options.font_scale));
    FigureOptions fo = figure_options(options, 0);
    fo.height_px = rows * row_h + 60;
    parts.emplace_back(rows, cols, fo);
    Figure& fig = parts.back();
    fig.set_title("Contact events of " + runs[0].label + (runs.size() > 1 ? " (outlines: other runs)" : "") +
                  ": foot path, triangle = planned landing");
    for (int i = 0; i < rows * cols; ++i) {
      Axes& ax = fig.axes(i / cols, i % cols);
      if (i >= n) {
        ax.set_title("");
        ax.set_grid(false);
        ax.set_legend(LegendLocation::kNone);
        continue;
      }
      const LoggedEvent& e = chosen[static_cast<std::size_t>(i)];
      const ChannelData& tr0 = runs[0].channel("/truth");
      const std::size_t row0 = tr0.nearest(e.t_s);
      const double cx = tr0.at(pose_field(e.foot), row0, 0);
      ax.set_title(fmt(e.t_s, 2) + " s " + event_label(e));
      ax.set_xlabel("x", "m");
      ax.set_ylabel("z", "m");
      ax.set_xlim(cx - half_x, cx + half_x);
      ax.set_ylim(cz0, cz1);
      ax.set_equal_aspect(true);
      ax.set_legend(LegendLocation::kNone);
      draw_terrain_side(ax, runs[0], tr0, cx - 1.0, cx + 1.0, cz0 - 0.05, "");
      for (std::size_t r = 0; r < runs.size(); ++r) {
        const ChannelData& tr = runs[r].channel("/truth");
        const std::size_t row = tr.nearest(e.t_s);
        const auto shapes_now = robot_at(shapes[r], poses[r], tr.t_s[row]);
        if (r == 0) {
          draw_robot(ax, shapes_now, tr.at("waist_position_m", row, 1), 0, false, {30, 30, 30}, false, "");
        } else {
          draw_robot(ax, shapes_now, tr.at("waist_position_m", row, 1), 0, true, overlay_style(3, r).color, false, "");
        }
        // The event foot's path from 0.8 s before to 0.3 s after.
        std::vector<double> px, pz;
        for (std::size_t k = 0; k < tr.size(); ++k) {
          if (tr.t_s[k] < e.t_s - 0.8 || tr.t_s[k] > e.t_s + 0.3) continue;
          px.push_back(tr.at(pose_field(e.foot), k, 0));
          pz.push_back(tr.at(pose_field(e.foot), k, 2));
        }
        ax.plot(px, pz, "", run_style(runs, r, 3, style(kZmp, LineStyle::kSolid, 2.0)));
      }
      ax.scatter({e.target_m[0]}, {e.target_m[2]}, "", marker_style({120, 0, 140}, Marker::kTriangle, 13.0));
    }
  }
  return parts;
}

// ---------------------------------------------------------------------------------------------
// Rendering and writing.

Image render_walk_figure(const std::string& file, const std::vector<WalkLog>& runs, const WalkFigureOptions& options) {
  if (file == "cog_zmp.png") return cog_zmp_figure(runs, options).render();
  if (file == "sole_xz.png") return sole_xz_figure(runs, options).render();
  if (file == "footprints.png") return footprints_figure(runs, options).render();
  if (file == "contact.png") return contact_figure(runs, options).render();
  if (file == "snapshots.png") {
    std::vector<Figure> parts = snapshot_figures(runs, options);
    std::vector<Image> images;
    for (Figure& f : parts) images.push_back(f.render());
    return stack_images(images);
  }
  throw InputError("plot: unknown figure '" + file + "'");
}

std::vector<FigureReport> write_walk_figures(const std::vector<WalkLog>& runs, const std::string& out_dir,
                                             std::ostream* out, const WalkFigureOptions& options) {
  options.validate();
  if (runs.empty()) throw InputError("plot: no log to plot");
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError(out_dir + ": cannot create the output folder (" + ec.message() + ")");
  std::vector<FigureReport> reports;
  for (const std::string& file : walk_figure_files()) {
    FigureReport rep;
    rep.file = file;
    try {
      const Image im = render_walk_figure(file, runs, options);
      rep.path = (std::filesystem::path(out_dir) / file).string();
      write_file(rep.path, encode_png(im, 6));
      rep.written = true;
      if (out) *out << "  wrote " << rep.path << "\n";
    } catch (const MissingData& e) {
      rep.missing = e.missing();
      rep.path.clear();
      // Name the run that lacks it (the first one that does).
      const std::string who = !e.run().empty() ? e.run() : (runs.size() == 1 ? runs[0].label : "one of the logs");
      if (out) *out << "  skipped " << file << ": the log " << who << " has no " << e.missing() << "\n";
    }
    reports.push_back(rep);
  }
  return reports;
}

std::vector<FigureReport> plot_walk_logs(const std::vector<std::string>& log_paths, const std::string& out_dir,
                                         std::ostream* out, const WalkFigureOptions& options) {
  const std::vector<std::string> labels = default_run_labels(log_paths);
  std::vector<WalkLog> runs;
  for (std::size_t i = 0; i < log_paths.size(); ++i) {
    runs.push_back(read_walk_log(log_paths[i]));
    runs.back().label = labels[i];
  }
  return write_walk_figures(runs, out_dir, out, options);
}

}  // namespace biped::plot
