// Series validation and time figures built from a list of series.
#include "plot/series.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "base/input_error.h"

namespace biped::plot {
namespace {

Series ramp(const std::string& name, const std::string& unit, double t0, double t1, double v0, double v1) {
  Series s{name, unit, {}, {}};
  for (int k = 0; k <= 100; ++k) {
    s.t_s.push_back(t0 + (t1 - t0) * k / 100.0);
    s.v.push_back(v0 + (v1 - v0) * k / 100.0);
  }
  return s;
}

TEST(PlotSeries, ValidateNamesTheSeries) {
  Series s{"zmp_x", "m", {0.0, 0.1}, {1.0}};
  try {
    s.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zmp_x"), std::string::npos) << e.what();
  }
  EXPECT_THROW((Series{"t", "m", {0.0, 0.2, 0.1}, {1.0, 2.0, 3.0}}.validate()), InputError);
  EXPECT_THROW((Series{"t", "m", {0.0, std::nan("")}, {1.0, 2.0}}.validate()), InputError);
  EXPECT_NO_THROW((Series{"t", "m", {0.0, 0.0, 0.1}, {1.0, std::nan(""), 3.0}}.validate()));
}

TEST(PlotSeries, CommonUnit) {
  EXPECT_EQ(common_unit({ramp("a", "m", 0, 1, 0, 1), ramp("b", "m", 0, 1, 0, 1)}), "m");
  EXPECT_EQ(common_unit({ramp("a", "m", 0, 1, 0, 1), ramp("b", "N", 0, 1, 0, 1)}), "");
  EXPECT_EQ(common_unit({}), "");
}

TEST(PlotSeries, TimeFigureSharesTheTimeRangeOfAllPanels) {
  TimePanel a, b;
  a.series = {ramp("cog x", "m", 0.5, 3.0, 0.0, 0.4)};
  b.series = {ramp("force", "N", 0.0, 2.0, 0.0, 600.0), ramp("force 2", "N", 1.0, 4.2, 0.0, 300.0)};
  Figure fig = time_figure({a, b}, "two panels");
  fig.layout();
  for (int r = 0; r < 2; ++r) {
    EXPECT_DOUBLE_EQ(fig.axes(r, 0).x_range().min, 0.0);
    EXPECT_DOUBLE_EQ(fig.axes(r, 0).x_range().max, 4.2);
  }
  // Same time maps to the same column in both panels.
  EXPECT_NEAR(fig.axes(0, 0).to_pixel(1.7, 0).x, fig.axes(1, 0).to_pixel(1.7, 0).x, 1e-9);
  EXPECT_LT(fig.axes(0, 0).box().y + fig.axes(0, 0).box().height, fig.axes(1, 0).box().y);
}

TEST(PlotSeries, SeriesPixelsLandWhereTheDataSays) {
  TimePanel p;
  p.series = {ramp("level", "m", 0.0, 4.0, 1.0, 1.0)};
  p.styles = {SeriesStyle{{255, 0, 255}, LineStyle::kSolid, 2.0}};
  p.y_limits = Range{0.0, 2.0};
  Figure fig = time_figure({p}, "");
  const Image im = fig.render();
  const Axes& ax = fig.axes(0, 0);
  const int col = ax.box().x + ax.box().width / 3;
  double wsum = 0.0, rsum = 0.0;
  for (int r = ax.box().y; r <= ax.box().y + ax.box().height; ++r) {
    const Color c = im.at(col, r);
    if (c.r > 200 && c.b > 200 && c.g < 230) {
      const double w = (255.0 - c.g) / 255.0;
      wsum += w;
      rsum += w * r;
    }
  }
  ASSERT_GT(wsum, 0.0);
  EXPECT_NEAR(rsum / wsum, ax.to_pixel(1.0, 1.0).y, 1.0);
  EXPECT_NEAR(ax.to_pixel(1.0, 1.0).y, ax.box().y + 0.5 * ax.box().height, 1e-9);
}

TEST(PlotSeries, SpansWithTheSameNameMakeOneLegendEntry) {
  auto legend_height = [](int spans) {
    TimePanel p;
    p.series = {ramp("cog", "m", 0.0, 4.0, 0.0, 1.0)};
    for (int k = 0; k < spans; ++k) p.spans.push_back({0.5 + k, 0.7 + k, "double support"});
    Figure fig = time_figure({p}, "");
    fig.layout();
    return fig.axes(0, 0).legend_box().height;
  };
  EXPECT_EQ(legend_height(1), legend_height(3));
  EXPECT_GT(legend_height(1), legend_height(0));
}

TEST(PlotSeries, BadPanelsThrow) {
  TimePanel p;
  p.series = {ramp("a", "m", 0, 1, 0, 1)};
  p.styles = {default_style(0), default_style(1)};
  EXPECT_THROW(time_figure({p}, "x"), InputError);
  EXPECT_THROW(time_figure({}, "empty"), InputError);
  TimePanel q;
  q.bands.push_back({ramp("lo", "m", 0, 1, 0, 1), ramp("hi", "m", 0, 2, 1, 2), "bounds"});
  EXPECT_THROW(time_figure({q}, "band"), InputError);
}

}  // namespace
}  // namespace biped::plot
