#include "plot/demo.h"

#include <cmath>
#include <string>
#include <vector>

#include "plot/series.h"

namespace biped::plot {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

Figure demo_figure(double phase_rad, const FigureOptions& options) {
  Figure fig(2, 2, options);
  fig.set_title("biped::plot demo (synthetic data)");

  // Synthetic walk: step period 0.8 s, 20 % double support, step length 0.2 m.
  const double period_s = 0.8, ds_s = 0.16, step_m = 0.2;
  const int steps = 6;
  const double t_end_s = steps * period_s;
  TimePanel cog;
  cog.title = "COG and ZMP (x)";
  cog.y_label = "x";
  Series cog_x{"COG x", "m", {}, {}}, zmp_ref{"ZMP x (reference)", "m", {}, {}}, zmp_meas{"ZMP x (measured)", "m", {}, {}};
  Series lo{"support min", "m", {}, {}}, hi{"support max", "m", {}, {}};
  for (int k = 0; k <= 960; ++k) {
    const double t = k * 0.005;
    const int step = std::min(steps - 1, static_cast<int>(t / period_s));
    const double foot = step * step_m;
    cog_x.t_s.push_back(t);
    cog_x.v.push_back(step_m * t / period_s - 0.5 * step_m + 0.02 * std::sin(2 * kPi * t / period_s + phase_rad));
    zmp_ref.t_s.push_back(t);
    zmp_ref.v.push_back(foot - 0.5 * step_m + 0.05);
    zmp_meas.t_s.push_back(t);
    zmp_meas.v.push_back(zmp_ref.v.back() + 0.012 * std::sin(37.0 * t + phase_rad) + 0.006 * std::cos(91.0 * t));
    lo.t_s.push_back(t);
    hi.t_s.push_back(t);
    const double in_step = t - step * period_s;
    const bool double_support = in_step < ds_s && step > 0;
    lo.v.push_back(foot - 0.5 * step_m - 0.07 - (double_support ? step_m : 0.0));
    hi.v.push_back(foot - 0.5 * step_m + 0.13);
  }
  cog.series = {cog_x, zmp_ref, zmp_meas};
  cog.bands.push_back({lo, hi, "support polygon", {120, 150, 200}, 0.25});
  for (int s = 1; s < steps; ++s) cog.spans.push_back({s * period_s, s * period_s + ds_s, "double support"});
  for (int s = 1; s < steps; ++s) cog.events.push_back({s * period_s, s % 2 ? "touch L" : "touch R"});
  draw_time_panel(fig.axes(0, 0), cog);
  fig.axes(0, 0).set_xlim(0.0, t_end_s);

  // Contact forces with thresholds.
  TimePanel contact;
  contact.title = "Ankle force and detection";
  contact.y_label = "force";
  Series fr{"F_z right", "N", {}, {}}, fl{"F_z left", "N", {}, {}};
  for (int k = 0; k <= 960; ++k) {
    const double t = k * 0.005;
    const double u = std::fmod(t, 2 * period_s) / (2 * period_s);
    const double load = 0.5 + 0.5 * std::cos(2 * kPi * u + phase_rad);
    fr.t_s.push_back(t);
    fr.v.push_back(560.0 * load + 15.0 * std::sin(50.0 * t));
    fl.t_s.push_back(t);
    fl.v.push_back(560.0 * (1.0 - load) + 15.0 * std::cos(43.0 * t));
  }
  contact.series = {fr, fl};
  contact.thresholds.push_back({60.0, "detection threshold"});
  contact.thresholds.push_back({20.0, "release threshold", {{200, 60, 60}, LineStyle::kDotted, 1.5}});
  for (int s = 0; s < steps; ++s) contact.events.push_back({s * period_s + 0.4, "detect"});
  draw_time_panel(fig.axes(0, 1), contact);
  fig.axes(0, 1).set_xlim(0.0, t_end_s);

  // Sole trajectories in x-z over a terrain profile, equal aspect.
  Axes& xz = fig.axes(1, 0);
  xz.set_title("Sole trajectories (x-z)");
  xz.set_xlabel("x", "m");
  xz.set_ylabel("z", "m");
  xz.set_equal_aspect(true);
  xz.polygon({-0.2, 0.45, 0.45, 0.95, 0.95, 1.3, 1.3, -0.2}, {0.0, 0.0, 0.02, 0.02, 0.0, 0.0, -0.05, -0.05},
             "terrain", {190, 170, 140}, 1.0, Color{110, 90, 60});
  for (int foot = 0; foot < 2; ++foot) {
    std::vector<double> x, z, land_x, land_z;
    for (int s = 0; s < 3; ++s) {
      const double x0 = (2 * s + foot) * step_m - 0.1, x1 = x0 + 2 * step_m;
      const double ground1 = (x1 > 0.45 && x1 < 0.95) ? 0.02 : 0.0;
      for (int k = 0; k <= 40; ++k) {
        const double u = k / 40.0;
        x.push_back(x0 + (x1 - x0) * (0.5 - 0.5 * std::cos(kPi * u)));
        z.push_back(0.06 * std::sin(kPi * u) + ground1 * u);
      }
      land_x.push_back(x1);
      land_z.push_back(ground1);
    }
    xz.plot(x, z, foot ? "left sole" : "right sole");
    SeriesStyle ls = default_style(4 + foot);
    xz.scatter(land_x, land_z, foot ? "left landing" : "right landing", ls);
  }

  // Top view: terrain tiles coloured by height, footprints, COG and ZMP paths.
  Axes& top = fig.axes(1, 1);
  top.set_title("Footprints (top view)");
  top.set_xlabel("x", "m");
  top.set_ylabel("y", "m");
  top.set_equal_aspect(true);
  const ColorScale heights{0.0, 0.03, Colormap::kHeight};
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 3; ++j) {
      const double h = 0.03 * std::fabs(std::sin(1.3 * i + 0.7 * j));
      top.rectangle(-0.2 + 0.2 * i, -0.3 + 0.2 * j, 0.0 + 0.2 * i, -0.1 + 0.2 * j, "", heights.at(h), 1.0,
                    Color{255, 255, 255});
    }
  top.colorbar(heights, "terrain height", "m");
  for (int s = 0; s < steps; ++s) {
    const double x = s * step_m, y = s % 2 ? 0.095 : -0.095;
    top.rectangle(x - 0.07, y - 0.04, x + 0.07, y + 0.04, s == 0 ? "planned footprint" : "", {255, 255, 255}, 0.35,
                  Color{0, 0, 0});
    top.rectangle(x - 0.065 + 0.01, y - 0.04 + 0.005, x + 0.075, y + 0.045, s == 0 ? "actual footprint" : "",
                  {213, 94, 0}, 0.0, Color{213, 94, 0});
  }
  std::vector<double> px, py, zx, zy;
  for (int k = 0; k <= 200; ++k) {
    const double u = k / 200.0 * (steps - 1);
    px.push_back(u * step_m);
    py.push_back(0.04 * std::sin(kPi * u + phase_rad));
    zx.push_back(std::round(u) * step_m);
    zy.push_back((static_cast<int>(std::round(u)) % 2 ? 0.095 : -0.095) * 0.8);
  }
  top.plot(px, py, "COG", default_style(0));
  top.plot(zx, zy, "ZMP", default_style(1));
  top.text(0.0, 0.17, "start");
  return fig;
}

}  // namespace biped::plot
