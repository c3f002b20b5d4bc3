// The sweep figures: byte-identical on a second render, fallen cells red and walked cells green
// where Axes::to_pixel puts them, error bars from the pixel of the interval's low bound to that of
// its high bound, panels of equal size beside one shared colour bar, bad input an InputError.
#include "plot/sweep_figures.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "base/input_error.h"

namespace biped::plot {
namespace {

bool reddish(const Color& c) { return c.r > c.g + 60 && c.r > c.b + 60; }
bool greenish(const Color& c) { return c.g > c.r + 40 && c.g > c.b + 40; }

/// Wilson score interval at 95 % (the kind of bounds `biped sweep report` passes).
RateInterval wilson(const std::string& label, int k, int n) {
  const double z = 1.959964, p = static_cast<double>(k) / n;
  const double d = 1.0 + z * z / n;
  const double c = (p + z * z / (2.0 * n)) / d;
  const double h = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / d;
  return {label, k, n, std::max(0.0, std::min(c - h, p)), std::min(1.0, std::max(c + h, p))};
}

/// A realistic map: 4 heights x 5 phases, 10 cases each, fewer walks on high blocks hit late.
std::vector<PhaseMapPanel> sample_panels(int count) {
  std::vector<PhaseMapPanel> panels;
  const char* titles[4] = {"reactive control", "no replan at detection", "no reactive control", "noise on"};
  for (int p = 0; p < count; ++p) {
    PhaseMapPanel panel;
    panel.title = titles[p];
    for (int h = 1; h <= 4; ++h) {
      for (int f = 1; f <= 5; ++f) {
        const int falls = std::min(10, std::max(0, (h - 1) * (f - 1) * (p + 1) / 2 - 1));
        panel.cells.push_back({0.01 * h, 0.1 + 0.2 * (f - 1), 10 - falls, 10});
      }
    }
    panels.push_back(panel);
  }
  return panels;
}

std::vector<RateInterval> sample_rates(int count) {
  std::vector<RateInterval> rates;
  const char* names[12] = {
      "default",           "no replan at detection", "no ground following", "stiff damping",
      "release gain 0.5",  "release gain 2",         "zmp inward offset 0", "no lead at rim",
      "no rise to stance", "plan landing height",    "sensor noise",        "all off"};
  const int walked[12] = {60, 57, 41, 50, 58, 55, 44, 52, 59, 47, 54, 0};
  for (int i = 0; i < count; ++i) rates.push_back(wilson(names[i % 12], walked[i % 12], 60));
  return rates;
}

TEST(SweepFigures, TwoRendersGiveTheSameBytes) {
  const auto panels = sample_panels(2);
  const auto a = phase_map_figure(panels, "Collision phase map").encode_png();
  const auto b = phase_map_figure(panels, "Collision phase map").encode_png();
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  const auto rates = sample_rates(12);
  const auto c = rate_figure(rates, "Walked rate per variant").encode_png();
  const auto d = rate_figure(rates, "Walked rate per variant").encode_png();
  ASSERT_GT(c.size(), 1000u);
  EXPECT_EQ(c, d);
  EXPECT_NE(a, c);
}

TEST(SweepFigures, SizeIsAtLeast1200x700) {
  for (int n = 1; n <= 4; ++n) {
    const Image im = phase_map_figure(sample_panels(n), "map").render();
    EXPECT_GE(im.width, 1200) << n;
    EXPECT_GE(im.height, 700) << n;
    EXPECT_GE(im.width, 500 * std::min(n, 2)) << "each panel gets at least 500 px, two per row";
    EXPECT_GE(im.height, 350 * ((n + 1) / 2)) << "a row of panels gets at least 350 px";
  }
  const Image im = rate_figure(sample_rates(30), "many").render();
  EXPECT_GE(im.width, 1200);
  EXPECT_GE(im.height, 30 * 40) << "rows of at least 40 px";
}

TEST(SweepFigures, FallenCellIsRedAndWalkedCellGreenWhereTheAxesPutThem) {
  PhaseMapPanel panel;
  panel.title = "two cells";
  panel.cells = {{0.02, 0.3, 0, 5}, {0.02, 0.6, 5, 5}};
  Figure fig = phase_map_figure({panel}, "red and green");
  const Image im = fig.render();
  const Axes& ax = fig.axes(0, 0);
  // Phases 0.3 and 0.6: cells [0.15, 0.45] and [0.45, 0.75]; one height, 2 cm +- 0.5 cm.
  struct Probe {
    double phase;
    bool (*expected)(const Color&);
    const char* what;
  };
  for (const Probe& pr : {Probe{0.3, reddish, "fallen"}, Probe{0.6, greenish, "walked"}}) {
    const PixelPoint c = ax.to_pixel(pr.phase, 2.0);
    const PixelPoint lo = ax.to_pixel(pr.phase - 0.15, 1.5), hi = ax.to_pixel(pr.phase + 0.15, 2.5);
    // The label "k/n" is centred on the cell centre: probe a quarter of the cell height below it,
    // then the whole cell (inset by 3 px from its white edges).
    const int cx = static_cast<int>(std::lround(c.x));
    const int cy = static_cast<int>(std::lround(c.y + 0.25 * (lo.y - hi.y)));
    EXPECT_TRUE(pr.expected(im.at(cx, cy))) << pr.what << " cell at " << cx << "," << cy;
    int match = 0, all = 0, label = 0;
    for (int y = static_cast<int>(hi.y) + 3; y <= static_cast<int>(lo.y) - 3; ++y)
      for (int x = static_cast<int>(lo.x) + 3; x <= static_cast<int>(hi.x) - 3; ++x) {
        const Color p = im.at(x, y);
        ++all;
        match += pr.expected(p);
        label += luminance(p) > 170.0;  // white text on the dark ends of the scale (fills ~100)
      }
    EXPECT_GT(match, 0.95 * all) << pr.what;
    EXPECT_GT(label, 20) << pr.what << ": no label";
  }
}

TEST(SweepFigures, CombinationsNotRunAreGrey) {
  PhaseMapPanel panel;
  panel.cells = {{0.01, 0.2, 1, 1}, {0.03, 0.8, 1, 2}};  // (1 cm, 0.8) and (3 cm, 0.2) not run
  Figure fig = phase_map_figure({panel}, "gaps");
  const Image im = fig.render();
  const Axes& ax = fig.axes(0, 0);
  for (const auto& [phase, cm] : std::vector<std::pair<double, double>>{{0.8, 1.0}, {0.2, 3.0}}) {
    const PixelPoint c = ax.to_pixel(phase, cm + 0.5);  // halfway to the cell's top, off the label
    const Color p = im.at(static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y)));
    EXPECT_EQ(p, (Color{228, 228, 228})) << phase << ", " << cm << " cm";
  }
  EXPECT_TRUE(greenish(im.at(static_cast<int>(std::lround(ax.to_pixel(0.2, 1.5).x)),
                             static_cast<int>(std::lround(ax.to_pixel(0.2, 1.5).y)))));
}

TEST(SweepFigures, PanelsHaveEqualBoxesInAGridOfTwoColumnsAndShareOneColourBar) {
  Figure fig = phase_map_figure(sample_panels(4), "four");
  const Image im = fig.render();
  const PixelRect b0 = fig.axes(0, 0).box();
  for (int p = 1; p < 4; ++p) {
    const PixelRect b = fig.axes(p / 2, p % 2).box();
    EXPECT_NEAR(b.width, b0.width, 1) << p << ": the grid cells are whole pixels";
    EXPECT_NEAR(b.height, b0.height, 1) << p;
  }
  EXPECT_GT(fig.axes(0, 1).box().x, b0.x + b0.width) << "panels overlap";
  EXPECT_GT(fig.axes(1, 0).box().y, b0.y + b0.height) << "rows overlap";
  EXPECT_EQ(fig.axes(1, 0).box().x, b0.x);
  const PixelRect bar = fig.colorbar_box();
  const PixelRect right = fig.axes(0, 1).box();
  ASSERT_GT(bar.width, 0);
  EXPECT_GT(bar.x, right.x + right.width);
  EXPECT_TRUE(reddish(im.at(bar.x + bar.width / 2, bar.y + bar.height - 2))) << "0 % at the bottom";
  EXPECT_TRUE(greenish(im.at(bar.x + bar.width / 2, bar.y + 2))) << "100 % at the top";
}

TEST(SweepFigures, PhaseMapTicksSitAtTheCellCentresInCentimetres) {
  Figure fig = phase_map_figure(sample_panels(1), "ticks");
  fig.layout();
  const Axes& ax = fig.axes(0, 0);
  EXPECT_EQ(ax.x_ticks().labels, (std::vector<std::string>{"0.1", "0.3", "0.5", "0.7", "0.9"}));
  EXPECT_EQ(ax.y_ticks().labels, (std::vector<std::string>{"1", "2", "3", "4"}));
  EXPECT_NEAR(ax.y_ticks().values[1], 2.0, 1e-9);
  EXPECT_NEAR(ax.x_range().min, 0.0, 1e-12);
  EXPECT_NEAR(ax.x_range().max, 1.0, 1e-12);
  EXPECT_NEAR(ax.y_range().min, 0.5, 1e-9);
  EXPECT_NEAR(ax.y_range().max, 4.5, 1e-9);
}

TEST(SweepFigures, ErrorBarSpansFromLowToHigh) {
  std::vector<RateInterval> rates = {
      {"first", 3, 10, 0.1, 0.6}, {"second", 9, 10, 0.55, 0.98}, {"third", 0, 10, 0.0, 0.3}};
  Figure fig = rate_figure(rates, "bars");
  const Image im = fig.render();
  const Axes& ax = fig.axes(0, 0);
  const PixelRect b = ax.box();
  const int n = static_cast<int>(rates.size());
  for (int i = 0; i < n; ++i) {
    const RateInterval& r = rates[static_cast<std::size_t>(i)];
    const double y = n - 1 - i;  // first entry in the top row
    const int row = static_cast<int>(std::lround(ax.to_pixel(0.0, y).y));
    int first = -1, last = -1;
    for (int x = b.x + 1; x < b.x + b.width; ++x) {
      if (luminance(im.at(x, row)) < 70.0) {
        if (first < 0) first = x;
        last = x;
      }
    }
    ASSERT_GE(first, 0) << r.label;
    EXPECT_NEAR(first, ax.to_pixel(100.0 * r.low, y).x, 2.0) << r.label;
    EXPECT_NEAR(last, ax.to_pixel(100.0 * r.high, y).x, 2.0) << r.label;
    // Its row is labelled with the entry's label.
    EXPECT_NE(ax.y_ticks().labels[static_cast<std::size_t>(n - 1 - i)].find(r.label), std::string::npos);
  }
  EXPECT_EQ(ax.y_ticks().labels[2], "first   3/10 (30 %)");
  EXPECT_NEAR(ax.to_pixel(0.0, 0.0).x, b.x, 1e-9) << "rate axis starts at 0 %";
}

TEST(SweepFigures, BadPhaseMapInputThrows) {
  const std::string t = "bad";
  auto panel_with = [](const PhaseMapCell& c) {
    PhaseMapPanel p;
    p.title = "p";
    p.cells = {{0.02, 0.5, 1, 2}, c};
    return std::vector<PhaseMapPanel>{p};
  };
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(phase_map_figure({}, t), InputError) << "no panels";
  EXPECT_THROW(phase_map_figure({PhaseMapPanel{"empty", {}}}, t), InputError) << "empty panel";
  EXPECT_THROW(phase_map_figure(panel_with({0.02, 0.3, 0, 0}), t), InputError) << "total 0";
  EXPECT_THROW(phase_map_figure(panel_with({0.02, 0.3, 0, -1}), t), InputError) << "total < 0";
  EXPECT_THROW(phase_map_figure(panel_with({0.02, 0.3, 3, 2}), t), InputError) << "walked > total";
  EXPECT_THROW(phase_map_figure(panel_with({0.02, 0.3, -1, 2}), t), InputError) << "walked < 0";
  EXPECT_THROW(phase_map_figure(panel_with({nan, 0.3, 1, 2}), t), InputError) << "NaN height";
  EXPECT_THROW(phase_map_figure(panel_with({inf, 0.3, 1, 2}), t), InputError) << "infinite height";
  EXPECT_THROW(phase_map_figure(panel_with({0.02, nan, 1, 2}), t), InputError) << "NaN phase";
  EXPECT_THROW(phase_map_figure(panel_with({0.02, 1.5, 1, 2}), t), InputError) << "phase > 1";
  auto five = sample_panels(4);
  five.push_back(five[0]);
  EXPECT_THROW(phase_map_figure(five, t), InputError) << "more than 4 panels";
  try {
    phase_map_figure(panel_with({0.02, 0.3, 3, 2}), t);
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cell 1"), std::string::npos) << m;
    EXPECT_NE(m.find("walked = 3"), std::string::npos) << m;
  }
}

TEST(SweepFigures, BadRateInputThrows) {
  const std::string t = "bad";
  const double nan = std::nan("");
  EXPECT_THROW(rate_figure({}, t), InputError) << "empty list";
  EXPECT_THROW(rate_figure({{"a", 0, 0, 0.0, 0.0}}, t), InputError) << "no trials";
  EXPECT_THROW(rate_figure({{"a", 1, -2, 0.0, 1.0}}, t), InputError) << "negative trials";
  EXPECT_THROW(rate_figure({{"a", 6, 5, 0.5, 1.0}}, t), InputError) << "successes > trials";
  EXPECT_THROW(rate_figure({{"a", -1, 5, 0.0, 0.5}}, t), InputError) << "successes < 0";
  EXPECT_THROW(rate_figure({{"a", 2, 4, 0.6, 0.9}}, t), InputError) << "rate below the interval";
  EXPECT_THROW(rate_figure({{"a", 2, 4, 0.1, 0.4}}, t), InputError) << "rate above the interval";
  EXPECT_THROW(rate_figure({{"a", 2, 4, 0.4, 0.3}}, t), InputError) << "low > high";
  EXPECT_THROW(rate_figure({{"a", 2, 4, -0.1, 0.8}}, t), InputError) << "low < 0";
  EXPECT_THROW(rate_figure({{"a", 2, 4, 0.2, 1.1}}, t), InputError) << "high > 1";
  EXPECT_THROW(rate_figure({{"a", 2, 4, nan, 0.8}}, t), InputError) << "NaN bound";
  EXPECT_NO_THROW(rate_figure({{"a", 2, 4, 0.5, 0.5}, {"b", 4, 4, 0.4, 1.0}, {"", 0, 3, 0.0, 0.0}}, t));
}

TEST(SweepFigures, WritesFiguresWhereAsked) {
  // BIPED_PLOT_SWEEP_OUT=DIR keeps the figures for a human to look at; by default they go to a
  // temporary folder and only their existence is checked.
  const char* out = std::getenv("BIPED_PLOT_SWEEP_OUT");
  const std::string dir = out ? std::string(out) : ::testing::TempDir() + "sweep_figures_test";
  std::filesystem::create_directories(dir);
  phase_map_figure(sample_panels(1), "Collision phase map: walked rate, 10 cases per cell")
      .save_png(dir + "/sweep_phase_map_1.png");
  phase_map_figure(sample_panels(2), "Collision phase map: walked rate, 10 cases per cell")
      .save_png(dir + "/sweep_phase_map_2.png");
  phase_map_figure(sample_panels(4), "Collision phase map: walked rate, 10 cases per cell")
      .save_png(dir + "/sweep_phase_map_4.png");
  rate_figure(sample_rates(12), "Walked rate per variant (60 cases each, 95 % Wilson interval)")
      .save_png(dir + "/sweep_rates_12.png");
  rate_figure(sample_rates(3), "Walked rate per variant").save_png(dir + "/sweep_rates_3.png");
  // Edge cases to eyeball: a dense grid with gaps and uneven phases next to a single cell; many
  // long labels.
  PhaseMapPanel dense{"dense, uneven, gaps", {}};
  for (int h = 0; h < 8; ++h)
    for (int f = 0; f < 12; ++f)
      if ((h + f) % 7 != 3)
        dense.cells.push_back({0.005 * h, 0.04 + 0.08 * f + 0.01 * (f % 2), (h * f) % 4, 3});
  phase_map_figure({dense, PhaseMapPanel{"one cell", {{0.02, 0.5, 2, 3}}}}, "Dense grid")
      .save_png(dir + "/sweep_phase_map_dense.png");
  std::vector<RateInterval> many = sample_rates(20);
  for (RateInterval& r : many) r.label = "controller.reactive." + r.label + " = false";
  rate_figure(many, "Twenty variants with long labels").save_png(dir + "/sweep_rates_long.png");
  for (const char* f : {"sweep_phase_map_1.png", "sweep_phase_map_4.png", "sweep_rates_12.png", "sweep_rates_long.png"}) {
    EXPECT_GT(std::filesystem::file_size(dir + "/" + f), 1000u) << f;
  }
}

}  // namespace
}  // namespace biped::plot
