// The rendered pixels are where the data says: lines on tick rows, events on tick columns,
// bands between their bounds, nothing outside the box; plus layout and validation checks.
// Positions are measured by scanning the image, independently of Axes::to_pixel.
#include "plot/figure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/input_error.h"

namespace biped::plot {
namespace {

constexpr Color kMagenta{255, 0, 255};
constexpr Color kGreen{0, 200, 0};

bool near_color(const Color& a, const Color& b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

/// Darkness (255 - grey level) of a pixel.
double darkness(const Color& c) { return 255.0 - luminance(c); }

/// Centroids of runs of "dark" pixels (darkness > 60) along a column (rows) or a row (cols),
/// weighted by darkness.
std::vector<double> dark_run_centroids(const Image& im, bool along_column, int fixed, int from, int to) {
  std::vector<double> out;
  double wsum = 0.0, psum = 0.0;
  for (int k = from; k <= to + 1; ++k) {
    const bool inside = k <= to;
    const double d = inside ? darkness(along_column ? im.at(fixed, k) : im.at(k, fixed)) : 0.0;
    if (d > 60.0) {
      wsum += d;
      psum += d * k;
    } else if (wsum > 0.0) {
      out.push_back(psum / wsum);
      wsum = psum = 0.0;
    }
  }
  return out;
}

/// Coverage-weighted centroid of pixels near colour c along a column (rows) or row (cols).
double color_centroid(const Image& im, const Color& c, bool along_column, int fixed, int from, int to, int* count) {
  double wsum = 0.0, psum = 0.0;
  *count = 0;
  for (int k = from; k <= to; ++k) {
    const Color p = along_column ? im.at(fixed, k) : im.at(k, fixed);
    // Coverage of c over white: the green channel drops from 255 (white) to c.g.
    const double cover_r = c.r == 255 ? 0.0 : (255.0 - p.r) / (255.0 - c.r);
    const double cover_g = c.g == 255 ? 0.0 : (255.0 - p.g) / (255.0 - c.g);
    const double w = std::max(cover_r, cover_g);
    const bool hue_ok = c.r == 255 ? p.r > 200 && p.b > 200 : p.g > p.r + 40;
    if (!hue_ok || w < 0.15) continue;
    wsum += w;
    psum += w * k;
    ++*count;
  }
  return wsum > 0.0 ? psum / wsum : std::nan("");
}

std::size_t index_of(const Ticks& t, const std::string& label) {
  for (std::size_t i = 0; i < t.labels.size(); ++i)
    if (t.labels[i] == label) return i;
  return t.labels.size();
}

SeriesStyle solid(const Color& c, double width = 2.0) {
  SeriesStyle s;
  s.color = c;
  s.width_px = width;
  return s;
}

TEST(PlotFigure, HorizontalLineAtOneLandsOnTheRowOfTheTickLabelledOne) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  ax.set_xlabel("time", "s");
  ax.set_ylabel("position", "m");
  ax.plot({0.0, 5.0}, {1.0, 1.0}, "", solid(kMagenta));
  ax.plot({0.0, 5.0}, {-0.3, 2.2}, "", solid({0, 0, 0}));  // widens the automatic range
  const Image im = fig.render();
  const PixelRect b = ax.box();
  const Ticks& yt = ax.y_ticks();
  const std::size_t i1 = index_of(yt, "1.0") < yt.labels.size() ? index_of(yt, "1.0") : index_of(yt, "1");
  ASSERT_LT(i1, yt.labels.size()) << "no tick labelled 1";
  // Tick marks left of the frame, found in the image (top to bottom = values descending).
  const auto rows = dark_run_centroids(im, true, b.x - 3, b.y - 2, b.y + b.height + 2);
  ASSERT_EQ(rows.size(), yt.values.size());
  const double tick_row = rows[yt.values.size() - 1 - i1];
  // The line, found in the image at a column away from the other series' crossing.
  int n = 0;
  const double line_row = color_centroid(im, kMagenta, true, b.x + b.width / 8, b.y, b.y + b.height, &n);
  ASSERT_GT(n, 0);
  EXPECT_NEAR(line_row, tick_row, 1.0);
  EXPECT_NEAR(line_row, ax.to_pixel(2.0, 1.0).y, 1.0);
}

TEST(PlotFigure, EventAtTwoSecondsLandsOnTheColumnOfTheTickLabelledTwo) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  ax.plot({0.0, 4.6}, {0.0, 1.0}, "", solid({0, 0, 0}));
  ax.event(2.0, "touch", kGreen, LineStyle::kSolid);
  const Image im = fig.render();
  const PixelRect b = ax.box();
  const Ticks& xt = ax.x_ticks();
  const std::size_t i2 = index_of(xt, "2") < xt.labels.size() ? index_of(xt, "2") : index_of(xt, "2.0");
  ASSERT_LT(i2, xt.labels.size()) << "no tick labelled 2";
  const auto cols = dark_run_centroids(im, false, b.y + b.height + 3, b.x - 2, b.x + b.width + 2);
  ASSERT_EQ(cols.size(), xt.values.size());
  int n = 0;
  const double event_col = color_centroid(im, kGreen, false, b.y + b.height / 4, b.x, b.x + b.width, &n);
  ASSERT_GT(n, 0);
  EXPECT_NEAR(event_col, cols[i2], 1.0);
  EXPECT_NEAR(event_col, ax.to_pixel(2.0, 0.0).x, 1.0);
}

TEST(PlotFigure, AutomaticTicksAreNiceAndCoverTheData) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  ax.plot({0.13, 4.87}, {-0.031, 0.047}, "");
  fig.layout();
  for (const Ticks* t : {&ax.x_ticks(), &ax.y_ticks()}) {
    ASSERT_GE(t->values.size(), 3u);
    const double e = std::floor(std::log10(t->step) + 1e-9);
    const double m = std::round(t->step / std::pow(10.0, e));
    EXPECT_TRUE(m == 1 || m == 2 || m == 5) << t->step;
  }
  const Range x = ax.x_range(), y = ax.y_range();
  EXPECT_LE(x.min, 0.13);
  EXPECT_GE(x.max, 4.87);
  EXPECT_LE(y.min, -0.031);
  EXPECT_GE(y.max, 0.047);
  // The ticks span the range: less than a step of axis left without a tick at either end.
  EXPECT_LT(ax.x_ticks().values.front() - x.min, ax.x_ticks().step);
  EXPECT_LT(x.max - ax.x_ticks().values.back(), ax.x_ticks().step);
  EXPECT_LT(ax.y_ticks().values.front() - y.min, ax.y_ticks().step);
  EXPECT_LT(y.max - ax.y_ticks().values.back(), ax.y_ticks().step);
}

TEST(PlotFigure, XTickLabelsDoNotCrowd) {
  Figure fig(1, 4, FigureOptions{1280, 720});
  for (int c = 0; c < 4; ++c) fig.axes(0, c).plot({-12345.0, 98765.0}, {0.0, 1.0}, "");
  fig.layout();
  for (int c = 0; c < 4; ++c) {
    const Axes& ax = fig.axes(0, c);
    const double spacing = ax.to_pixel(ax.x_ticks().step, 0).x - ax.to_pixel(0, 0).x;
    EXPECT_GE(spacing, 7.0 * 11.0) << "labels like '-20000' need about 7 glyphs";
  }
}

TEST(PlotFigure, BandFillsBetweenItsBounds) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  ax.set_grid(false);
  ax.set_xlim(0.0, 10.0);
  ax.set_ylim(0.0, 1.0);
  const Color blue{0, 0, 255};
  std::vector<double> x, lo, hi;
  for (int k = 0; k <= 100; ++k) {
    x.push_back(0.1 * k);
    lo.push_back(0.1 + 0.05 * x.back());
    hi.push_back(lo.back() + 0.3);
  }
  ax.band(x, lo, hi, "", blue, 0.5);
  const Image im = fig.render();
  const Color expected{128, 128, 255};  // half blue over white
  for (double xs : {1.0, 3.0, 5.5, 8.0}) {
    const PixelPoint top = ax.to_pixel(xs, 0.1 + 0.05 * xs + 0.3), bottom = ax.to_pixel(xs, 0.1 + 0.05 * xs);
    const int col = static_cast<int>(std::lround(top.x));
    int first = -1, last = -1;
    for (int r = ax.box().y + 1; r < ax.box().y + ax.box().height; ++r) {
      const Color p = im.at(col, r);
      if (near_color(p, expected, 3)) {
        if (first < 0) first = r;
        last = r;
      } else {
        const bool inside = r > top.y + 1.5 && r < bottom.y - 1.5;
        EXPECT_FALSE(inside) << "row " << r << " at x " << xs << " not filled";
        if (r < top.y - 1.5 || r > bottom.y + 1.5) {
          EXPECT_EQ(p, (Color{255, 255, 255})) << "row " << r;
        }
      }
    }
    EXPECT_NEAR(first, top.y, 1.5) << xs;
    EXPECT_NEAR(last, bottom.y, 1.5) << xs;
  }
}

TEST(PlotFigure, DataOutsideTheLimitsDrawsNothingOutsideTheBox) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  ax.set_title("clip");
  ax.set_xlabel("x", "m");
  ax.set_ylabel("y", "m");
  ax.set_xlim(0.0, 1.0);
  ax.set_ylim(0.0, 1.0);
  ax.plot({-5.0, 0.5, 5.0, 0.5, 1e12}, {-5.0, 3.0, 0.5, -2.0, -1e12}, "", solid(kMagenta, 4.0));
  SeriesStyle dashed = solid({0, 160, 0}, 3.0);
  dashed.line = LineStyle::kDashed;
  dashed.marker = Marker::kSquare;
  dashed.marker_spacing_px = 5.0;
  ax.plot({-1.0, 2.0}, {0.98, 1.02}, "", dashed);
  ax.band({-3.0, 4.0}, {-2.0, -2.0}, {0.2, 0.2}, "", {0, 120, 255}, 0.5);
  ax.rectangle(0.9, 0.9, 3.0, 3.0, "", {255, 120, 0}, 1.0, Color{200, 0, 0});
  ax.vspan(-2.0, 0.1, "", {255, 0, 0}, 0.3);
  ax.hline(5.0, "", solid({255, 0, 0}));
  ax.text(0.95, 0.5, "text running out of the box", {0, 0, 255});
  ax.set_legend(LegendLocation::kNone);
  const Image im = fig.render();
  const PixelRect b = ax.box();
  int outside = 0, inside = 0;
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      const Color p = im.at(x, y);
      const int chroma = std::max({p.r, p.g, p.b}) - std::min({p.r, p.g, p.b});
      if (chroma <= 24) continue;  // frame, ticks and labels are grey
      if (b.contains(x, y)) {
        ++inside;
      } else {
        ++outside;
      }
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_EQ(outside, 0);
}

TEST(PlotFigure, DashedAndDottedLinesHaveTheirRhythm) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  ax.set_grid(false);
  ax.set_xlim(0.0, 1.0);
  ax.set_ylim(0.0, 4.0);
  const LineStyle styles[3] = {LineStyle::kSolid, LineStyle::kDashed, LineStyle::kDotted};
  for (int i = 0; i < 3; ++i) {
    SeriesStyle s = solid({0, 0, 0});
    s.line = styles[i];
    ax.plot({0.0, 1.0}, {1.0 + i, 1.0 + i}, "", s);
  }
  const Image im = fig.render();
  std::vector<std::size_t> runs;
  for (int i = 0; i < 3; ++i) {
    const int row = static_cast<int>(std::lround(ax.to_pixel(0.0, 1.0 + i).y));
    const auto r = dark_run_centroids(im, false, row, ax.box().x + 3, ax.box().x + ax.box().width - 3);
    runs.push_back(r.size());
  }
  const double len = ax.box().width - 6.0;
  EXPECT_EQ(runs[0], 1u);
  EXPECT_NEAR(static_cast<double>(runs[1]), len / 21.0, 3.0);  // dash 14 + gap 7 px
  EXPECT_NEAR(static_cast<double>(runs[2]), len / 7.0, 4.0);   // dot 1 + gap 6 px
}

TEST(PlotFigure, MarkerIsCentredOnItsPoint) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  ax.set_grid(false);
  ax.set_xlim(0.0, 10.0);
  ax.set_ylim(0.0, 10.0);
  SeriesStyle s = solid(kMagenta);
  s.marker = Marker::kSquare;
  s.marker_size_px = 12.0;
  ax.scatter({3.3}, {6.1}, "", s);
  const Image im = fig.render();
  const PixelPoint p = ax.to_pixel(3.3, 6.1);
  double sx = 0, sy = 0, n = 0;
  for (int y = ax.box().y; y <= ax.box().y + ax.box().height; ++y)
    for (int x = ax.box().x; x <= ax.box().x + ax.box().width; ++x) {
      const Color c = im.at(x, y);
      if (c.g < 200 && c.r > 200 && c.b > 200) {
        sx += x;
        sy += y;
        n += 1;
      }
    }
  ASSERT_GT(n, 20);
  EXPECT_NEAR(sx / n, p.x, 0.75);
  EXPECT_NEAR(sy / n, p.y, 0.75);
}

TEST(PlotFigure, EqualAspectGivesTheSameScaleOnBothAxes) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  ax.set_equal_aspect(true);
  ax.plot({0.0, 1.4}, {0.0, 0.08}, "sole");
  fig.layout();
  const double sx = ax.to_pixel(1.0, 0.0).x - ax.to_pixel(0.0, 0.0).x;
  const double sy = ax.to_pixel(0.0, 0.0).y - ax.to_pixel(0.0, 1.0).y;
  EXPECT_NEAR(sx, sy, 1e-9 * sx);
  EXPECT_LE(ax.x_range().min, 0.0);
  EXPECT_GE(ax.x_range().max, 1.4);
}

TEST(PlotFigure, AutomaticLegendStaysOffTheData) {
  for (int shape = 0; shape < 3; ++shape) {
    Figure fig(1, 1);
    Axes& ax = fig.axes(0, 0);
    std::vector<double> x, y1, y2;
    for (int k = 0; k <= 400; ++k) {
      x.push_back(0.01 * k);
      const double s = shape == 0 ? 0.2 * x.back() : (shape == 1 ? std::sin(3.0 * x.back()) : -std::cos(2 * x.back()));
      y1.push_back(s);
      y2.push_back(0.5 * s + 0.1);
    }
    ax.plot(x, y1, "first series");
    ax.plot(x, y2, "second series");
    fig.layout();
    const PixelRect lb = ax.legend_box();
    ASSERT_GT(lb.width, 0);
    for (std::size_t k = 0; k < x.size(); ++k) {
      for (const auto* y : {&y1, &y2}) {
        const PixelPoint p = ax.to_pixel(x[k], (*y)[k]);
        EXPECT_FALSE(p.x > lb.x - 1 && p.x < lb.x + lb.width + 1 && p.y > lb.y - 1 && p.y < lb.y + lb.height + 1)
            << "shape " << shape << " point " << k;
      }
    }
    const PixelRect b = ax.box();
    EXPECT_TRUE(b.contains(lb.x, lb.y) && b.contains(lb.x + lb.width, lb.y + lb.height));
  }
}

TEST(PlotFigure, SubplotBoxesStayInTheirCellsAndDoNotOverlap) {
  Figure fig(2, 3);
  fig.set_title("grid");
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) {
      fig.axes(r, c).set_title("panel");
      fig.axes(r, c).set_xlabel("time", "s");
      fig.axes(r, c).set_ylabel("force", "N");
      fig.axes(r, c).plot({0.0, 1.0}, {0.0, 100.0 * (r + c)}, "");
    }
  fig.layout();
  const int W = fig.options().width_px, H = fig.options().height_px;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) {
      const PixelRect b = fig.axes(r, c).box();
      EXPECT_GE(b.x, c * W / 3);
      EXPECT_LE(b.x + b.width, (c + 1) * W / 3);
      EXPECT_GE(b.y, r * H / 2);
      EXPECT_LE(b.y + b.height, (r + 1) * H / 2);
      EXPECT_GT(b.width, 200);
      EXPECT_GT(b.height, 150);
    }
}

TEST(PlotFigure, FilledRectangleInDataCoordinates) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  ax.set_grid(false);
  ax.set_xlim(0.0, 1.0);
  ax.set_ylim(0.0, 1.0);
  const Color tile = colormap_color(Colormap::kHeight, 0.3);
  ax.rectangle(0.2, 0.1, 0.4, 0.5, "", tile);
  const Image im = fig.render();
  const PixelPoint a = ax.to_pixel(0.2, 0.5), c = ax.to_pixel(0.4, 0.1);
  int hits = 0, total = 0;
  for (int y = ax.box().y + 1; y < ax.box().y + ax.box().height; ++y)
    for (int x = ax.box().x + 1; x < ax.box().x + ax.box().width; ++x) {
      const bool in = x > a.x + 1 && x < c.x - 1 && y > a.y + 1 && y < c.y - 1;
      const bool out = x < a.x - 1 || x > c.x + 1 || y < a.y - 1 || y > c.y + 1;
      const bool is_tile = im.at(x, y) == tile;
      if (in) {
        ++total;
        hits += is_tile;
      }
      if (out) {
        EXPECT_FALSE(is_tile) << x << "," << y;
      }
    }
  EXPECT_EQ(hits, total);
  EXPECT_GT(total, 1000);
}

TEST(PlotFigure, QueriesBeforeLayoutAndBadInputThrow) {
  Figure fig(1, 2);
  EXPECT_THROW(fig.axes(0, 0).to_pixel(0, 0), std::logic_error);
  EXPECT_THROW(fig.axes(1, 0), std::out_of_range);
  EXPECT_THROW(fig.axes(0, 0).plot({0.0, 1.0}, {0.0}, "x"), InputError);
  EXPECT_THROW(fig.axes(0, 0).set_xlim(1.0, 0.0), InputError);
  EXPECT_THROW(fig.axes(0, 0).band({0.0}, {0.0}, {1.0}, "b", {0, 0, 0}, 1.5), InputError);
  EXPECT_THROW(Figure(0, 1), InputError);
  FigureOptions small;
  small.width_px = 100;
  EXPECT_THROW(Figure(1, 1, small), InputError);
}

TEST(PlotFigure, NanLeavesAGap) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  ax.set_grid(false);
  ax.set_xlim(0.0, 4.0);
  ax.set_ylim(0.0, 2.0);
  ax.plot({0.0, 1.0, 2.0, 3.0, 4.0}, {1.0, 1.0, std::nan(""), 1.0, 1.0}, "", solid({0, 0, 0}));
  const Image im = fig.render();
  const int row = static_cast<int>(std::lround(ax.to_pixel(0.0, 1.0).y));
  const auto runs = dark_run_centroids(im, false, row, ax.box().x + 2, ax.box().x + ax.box().width - 2);
  EXPECT_EQ(runs.size(), 2u);
}

TEST(PlotFigure, EventLabelNearTheRightEndStaysAboveTheBox) {
  Figure fig(1, 2);
  Axes& ax = fig.axes(0, 0);
  ax.set_xlim(0.0, 10.0);
  ax.set_ylim(0.0, 1.0);
  ax.event(9.9, "a rather long event label", kGreen);
  ax.event(1.0, "start", kGreen);
  const Image im = fig.render();
  const PixelRect b = ax.box();
  int found = 0;
  for (int y = 0; y < b.y; ++y)
    for (int x = 0; x < im.width; ++x) {
      const Color p = im.at(x, y);
      if (p.g > p.r + 40 && p.g > p.b + 40) {
        ++found;
        EXPECT_LE(x, b.x + b.width + 2) << "label pixel right of the box at " << x << "," << y;
      }
    }
  EXPECT_GT(found, 50);
}

TEST(PlotFigure, NonFiniteItemsAreSkipped) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  ax.plot({0.0, 1.0}, {0.0, 1.0}, "line");
  ax.vspan(nan, 1.0, "span", {200, 0, 0});
  ax.event(inf, "never", kGreen);
  ax.hline(nan, "nothing", solid({0, 0, 255}));
  ax.text(nan, 0.5, "no text");
  ax.polygon({0.0, nan, 1.0}, {0.0, 0.5, nan}, "", {0, 0, 255});
  EXPECT_NO_THROW(fig.render());
  EXPECT_DOUBLE_EQ(ax.x_range().min, 0.0);
  EXPECT_DOUBLE_EQ(ax.x_range().max, 1.0);
}

TEST(PlotFigure, CentredTextIsCentredOnItsAnchor) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  ax.set_grid(false);
  ax.set_xlim(0.0, 10.0);
  ax.set_ylim(0.0, 10.0);
  ax.text(3.0, 6.0, "HHHHHH", kMagenta, HAlign::kCenter, VAlign::kCenter);
  ax.text(7.0, 2.0, "HHHHHH", kGreen, HAlign::kRight, VAlign::kTop);
  const Image im = fig.render();
  // Bounding box of each text's pixels (H has no descender: the box is the cap height).
  auto bounds = [&](bool magenta, double& x0, double& x1, double& y0, double& y1) {
    x0 = y0 = 1e9;
    x1 = y1 = -1e9;
    for (int y = ax.box().y; y <= ax.box().y + ax.box().height; ++y)
      for (int x = ax.box().x; x <= ax.box().x + ax.box().width; ++x) {
        const Color c = im.at(x, y);
        const bool hit = magenta ? c.g < 160 && c.r > 200 && c.b > 200 : c.g > c.r + 60 && c.g > c.b + 60;
        if (!hit) continue;
        x0 = std::min(x0, x + 0.0);
        x1 = std::max(x1, x + 0.0);
        y0 = std::min(y0, y + 0.0);
        y1 = std::max(y1, y + 0.0);
      }
  };
  double x0, x1, y0, y1;
  bounds(true, x0, x1, y0, y1);
  const PixelPoint c = ax.to_pixel(3.0, 6.0);
  ASSERT_GT(x1 - x0, 40.0);
  EXPECT_NEAR(0.5 * (x0 + x1), c.x, 2.0);
  EXPECT_NEAR(0.5 * (y0 + y1), c.y, 2.0);
  bounds(false, x0, x1, y0, y1);
  const PixelPoint tr = ax.to_pixel(7.0, 2.0);
  EXPECT_NEAR(x1, tr.x, 4.0) << "right end on the anchor (the last glyph's side bearing is blank)";
  EXPECT_NEAR(y0, tr.y, 2.0) << "top on the anchor";
}

TEST(PlotFigure, FixedTicksReplaceTheAutomaticOnes) {
  Figure fig(1, 1);
  Axes& ax = fig.axes(0, 0);
  ax.set_xlim(0.0, 10.0);
  ax.set_ylim(0.0, 3.0);
  ax.set_xticks({-1.0, 1.0, 2.5, 7.0, 12.0}, {"out", "one", "two and a half", "seven", "out too"});
  ax.set_yticks({0.0, 1.0, 2.0}, {"a category", "another one", "a third, longer category name"});
  ax.plot({0.0, 10.0}, {0.5, 2.5}, "");
  const Image im = fig.render();
  EXPECT_EQ(ax.x_ticks().values, (std::vector<double>{1.0, 2.5, 7.0})) << "ticks outside the limits dropped";
  EXPECT_EQ(ax.x_ticks().labels, (std::vector<std::string>{"one", "two and a half", "seven"}));
  EXPECT_EQ(ax.y_ticks().labels.size(), 3u);
  const PixelRect b = ax.box();
  // Tick marks below the frame, found in the image, at the columns to_pixel gives.
  const auto cols = dark_run_centroids(im, false, b.y + b.height + 3, b.x - 2, b.x + b.width + 2);
  ASSERT_EQ(cols.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(cols[i], ax.to_pixel(ax.x_ticks().values[i], 0.0).x, 1.0);
  // The left margin holds the longest y label (about 28 glyphs of ~9 px).
  EXPECT_GT(b.x, 28 * 8);
  // Empty lists: no ticks at all.
  Figure bare(1, 1);
  bare.axes(0, 0).plot({0.0, 1.0}, {0.0, 1.0}, "");
  bare.axes(0, 0).set_yticks({}, {});
  bare.layout();
  EXPECT_TRUE(bare.axes(0, 0).y_ticks().values.empty());
  EXPECT_FALSE(bare.axes(0, 0).x_ticks().values.empty());
  EXPECT_THROW(ax.set_xticks({1.0, 2.0}, {"a"}), InputError);
  EXPECT_THROW(ax.set_xticks({2.0, 1.0}, {"a", "b"}), InputError);
  EXPECT_THROW(ax.set_yticks({1.0, 1.0}, {"a", "b"}), InputError);
  EXPECT_THROW(ax.set_yticks({std::nan("")}, {"a"}), InputError);
}

TEST(PlotFigure, ColorRampInterpolatesBetweenItsColours) {
  ColorRamp r;
  r.min = 0.0;
  r.max = 100.0;
  r.colors = {{200, 0, 0}, {250, 250, 100}, {0, 150, 50}};
  EXPECT_EQ(r.at(0.0), (Color{200, 0, 0}));
  EXPECT_EQ(r.at(50.0), (Color{250, 250, 100}));
  EXPECT_EQ(r.at(100.0), (Color{0, 150, 50}));
  EXPECT_EQ(r.at(25.0), (Color{225, 125, 50}));
  EXPECT_EQ(r.at(-5.0), r.at(0.0)) << "saturates";
  EXPECT_EQ(r.at(1e9), r.at(100.0)) << "saturates";
  EXPECT_EQ(r.at(std::nan("")), (Color{128, 128, 128}));
  EXPECT_NO_THROW(r.validate());
  ColorRamp one = r;
  one.colors.resize(1);
  EXPECT_THROW(one.validate(), InputError);
  ColorRamp flat = r;
  flat.max = flat.min;
  EXPECT_THROW(flat.validate(), InputError);
  EXPECT_THROW(Figure(1, 1).set_colorbar(flat, "x"), InputError);
}

TEST(PlotFigure, SharedColourBarKeepsTheSubplotBoxesEqual) {
  Figure fig(2, 3, FigureOptions{1500, 900});
  ColorRamp r;
  r.min = 0.0;
  r.max = 100.0;
  r.colors = {{200, 0, 0}, {0, 150, 50}};
  fig.set_colorbar(r, "walked", "%");
  for (int i = 0; i < 2; ++i)
    for (int c = 0; c < 3; ++c) {
      fig.axes(i, c).set_title("panel");
      fig.axes(i, c).set_ylabel("height", "cm");
      fig.axes(i, c).plot({0.0, 1.0}, {0.0, 1.0}, "");
    }
  const Image im = fig.render();
  const PixelRect b0 = fig.axes(0, 0).box();
  int right = 0;
  for (int i = 0; i < 2; ++i)
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(fig.axes(i, c).box().width, b0.width, 1) << i << "," << c;
      right = std::max(right, fig.axes(i, c).box().x + fig.axes(i, c).box().width);
    }
  const PixelRect bar = fig.colorbar_box();
  ASSERT_GT(bar.width, 0);
  EXPECT_GT(bar.x, right + 10);
  EXPECT_LT(bar.x + bar.width + 60, im.width) << "room for its tick labels and label";
  EXPECT_EQ(bar.y, b0.y) << "from the top of the first row";
  EXPECT_EQ(bar.y + bar.height, fig.axes(1, 0).box().y + fig.axes(1, 0).box().height)
      << "to the bottom of the last";
  EXPECT_TRUE(near_color(im.at(bar.x + bar.width / 2, bar.y + bar.height - 1), r.colors.front(), 3));
  EXPECT_TRUE(near_color(im.at(bar.x + bar.width / 2, bar.y + 1), r.colors.back(), 3));
  // Without it the grid takes the whole width, as before.
  Figure plain(1, 1, FigureOptions{1500, 900});
  plain.axes(0, 0).plot({0.0, 1.0}, {0.0, 1.0}, "");
  plain.layout();
  EXPECT_EQ(plain.colorbar_box().width, 0);
  EXPECT_GT(plain.axes(0, 0).box().width, 1500 - 200);
}

TEST(PlotFigure, SavingToAMissingDirectoryNamesThePath) {
  Figure fig(1, 1);
  fig.axes(0, 0).plot({0.0, 1.0}, {0.0, 1.0}, "");
  try {
    fig.save_png("/nonexistent-dir/plot.png");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/plot.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace biped::plot
