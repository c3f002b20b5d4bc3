// The figures of `biped tune thresholds` (plot/tuning_figures.h): byte-identical on a second
// render, their sizes, the predicted and measured curves, the bound and the tuned threshold drawn
// where the axes put them, infinite delays (a rise that never reaches the threshold) no break of
// the limits, residual points where the axes put them, bad input an InputError.
#include "plot/tuning_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "base/input_error.h"

namespace biped::plot {
namespace {

bool near_colour(const Color& a, const Color& b, int tol = 40) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

// Some pixel within `r` px of (x, y) has colour `c`.
bool colour_near(const Image& im, const PixelPoint& p, const Color& c, int r = 3) {
  const int cx = static_cast<int>(std::lround(p.x)), cy = static_cast<int>(std::lround(p.y));
  for (int y = cy - r; y <= cy + r; ++y)
    for (int x = cx - r; x <= cx + r; ++x)
      if (x >= 0 && y >= 0 && x < im.width && y < im.height && near_colour(im.at(x, y), c)) return true;
  return false;
}

// A curve as cmd_tune.cpp builds it: 21 thresholds 0.5 .. 10.5 mm, predicted false falling from
// 100 per 1000, measured constant at 20 per 1000, delays rising, the last predicted delay infinite.
ThresholdCurve sample_curve() {
  ThresholdCurve c;
  c.title = "horizontal collision (eq. 22): controller.reactive.horizontal_detect_m";
  c.axis_label = "horizontal_detect_m";
  c.axis_unit = "mm";
  for (int i = 0; i <= 20; ++i) {
    const double th = 0.5 + 0.5 * i;
    c.threshold.push_back(th);
    c.predicted_false_per_1000.push_back(100.0 * std::exp(-th));
    c.measured_false_per_1000.push_back(20.0);
    c.predicted_mean_delay_ms.push_back(i == 20 ? std::numeric_limits<double>::infinity() : 2.0 * th);
    c.measured_median_delay_ms.push_back(i < 2 ? std::nan("") : 2.5 * th);
    c.measured_p90_delay_ms.push_back(4.0 * th);
  }
  c.current = 8.0;
  c.tuned = 4.0;
  c.bound_per_1000 = 1.0;
  return c;
}

std::vector<ResidualPanel> sample_panels(int n) {
  std::vector<ResidualPanel> panels;
  for (int p = 0; p < n; ++p) {
    ResidualPanel r;
    r.title = "panel " + std::to_string(p);
    r.xlabel = "model quantile";
    r.xunit = "mm";
    r.ylabel = "observed - model";
    r.yunit = "mm";
    for (int i = 0; i < 50; ++i) {
      r.x.push_back(0.1 * i);
      r.y.push_back(0.05 * std::sin(0.7 * i + p));
    }
    panels.push_back(r);
  }
  return panels;
}

TEST(TuningFigures, TwoRendersGiveTheSameBytes) {
  const auto a = threshold_curve_figure(sample_curve()).encode_png();
  const auto b = threshold_curve_figure(sample_curve()).encode_png();
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  ThresholdCurve other = sample_curve();
  other.tuned = 6.0;
  EXPECT_NE(threshold_curve_figure(other).encode_png(), a);
  const auto c = residual_figure(sample_panels(4), "fit residuals").encode_png();
  EXPECT_EQ(residual_figure(sample_panels(4), "fit residuals").encode_png(), c);
  EXPECT_NE(c, a);
}

TEST(TuningFigures, Sizes) {
  const Image curve = threshold_curve_figure(sample_curve()).render();
  EXPECT_EQ(curve.width, 1400);
  EXPECT_EQ(curve.height, 1000);
  for (int n = 1; n <= 4; ++n) {
    const Image im = residual_figure(sample_panels(n), "r").render();
    EXPECT_EQ(im.width, 1400) << n;
    EXPECT_EQ(im.height, 420 * n + 80) << n;
  }
}

TEST(TuningFigures, CurvesBoundAndTunedThresholdWhereTheAxesPutThem) {
  const ThresholdCurve c = sample_curve();
  Figure fig = threshold_curve_figure(c);
  const Image im = fig.render();
  const Axes& top = fig.axes(0, 0);
  // At 2 mm and 3 mm: the predicted curve in the first style's colour, the measured in the second's.
  for (const double th : {2.0, 3.0}) {
    SCOPED_TRACE(th);
    EXPECT_TRUE(colour_near(im, top.to_pixel(th, 100.0 * std::exp(-th)), default_style(0).color));
    EXPECT_TRUE(colour_near(im, top.to_pixel(th, 20.0), default_style(1).color));
    // Nothing of either far from both curves, at 60 per 1000.
    EXPECT_FALSE(colour_near(im, top.to_pixel(th, 60.0), default_style(0).color));
    EXPECT_FALSE(colour_near(im, top.to_pixel(th, 60.0), default_style(1).color));
  }
  // The tuned threshold: a red vertical line in both panels.
  for (int row = 0; row < 2; ++row) {
    const Axes& ax = fig.axes(row, 0);
    const PixelRect b = ax.box();
    const int x = static_cast<int>(std::lround(ax.to_pixel(c.tuned, 0.0).x));
    int red = 0;
    for (int y = b.y + 1; y < b.y + b.height; ++y) {
      for (int dx = -1; dx <= 1; ++dx) red += near_colour(im.at(x + dx, y), {200, 40, 40}, 30) ? 1 : 0;
    }
    EXPECT_GT(red, b.height / 4) << "row " << row;
  }
  // The bound: grey pixels (a dashed line) along its height.
  {
    const PixelRect b = top.box();
    const int y = static_cast<int>(std::lround(top.to_pixel(0.0, c.bound_per_1000).y));
    int grey = 0;
    for (int x = b.x + 1; x < b.x + b.width; ++x) {
      for (int dy = -1; dy <= 1; ++dy) grey += near_colour(im.at(x, y + dy), {120, 120, 120}, 20) ? 1 : 0;
    }
    EXPECT_GT(grey, b.width / 5);
  }
  // The infinite predicted delay is a gap: the delay axis ends near the largest finite delay
  // (p90 at 10.5 mm: 42 ms), not at infinity.
  const Range yr = fig.axes(1, 0).y_range();
  EXPECT_TRUE(std::isfinite(yr.max));
  EXPECT_GE(yr.max, 42.0);
  EXPECT_LT(yr.max, 100.0);
}

TEST(TuningFigures, ResidualPointsWhereTheAxesPutThem) {
  ResidualPanel p;
  p.title = "one point";
  p.xlabel = "x";
  p.ylabel = "y";
  p.x = {1.0, 2.0, 3.0};
  p.y = {0.5, -0.5, 0.25};
  Figure fig = residual_figure({p}, "points");
  const Image im = fig.render();
  const Axes& ax = fig.axes(0, 0);
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    const PixelPoint c = ax.to_pixel(p.x[i], p.y[i]);
    EXPECT_TRUE(colour_near(im, c, default_style(0).color, 2)) << i;
  }
  // The zero line, grey, between the points.
  EXPECT_TRUE(colour_near(im, ax.to_pixel(1.5, 0.0), {120, 120, 120}, 1));
  // Away from every point and the zero line: background.
  EXPECT_FALSE(colour_near(im, ax.to_pixel(1.5, 0.4), default_style(0).color, 3));
}

TEST(TuningFigures, BadInputIsAnInputError) {
  ThresholdCurve empty;
  empty.title = "empty";
  EXPECT_THROW(threshold_curve_figure(empty), InputError);
  ThresholdCurve uneven = sample_curve();
  uneven.measured_p90_delay_ms.pop_back();
  try {
    threshold_curve_figure(uneven);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vectors of different lengths"), std::string::npos) << e.what();
  }
  EXPECT_THROW(residual_figure({}, "none"), InputError);
  EXPECT_THROW(residual_figure(sample_panels(5), "five"), InputError);
  std::vector<ResidualPanel> bad = sample_panels(1);
  bad[0].y.pop_back();
  try {
    residual_figure(bad, "bad");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("panel 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace biped::plot
