// Default styles stay distinct in greyscale; colormaps; validation.
#include "plot/style.h"

#include <gtest/gtest.h>

#include <cmath>

#include "base/input_error.h"

namespace biped::plot {
namespace {

constexpr double kMinGreyDifference = 40.0;

TEST(PlotStyle, DefaultStylesDifferInGreyOrInDashPattern) {
  for (std::size_t i = 0; i < kNumDefaultStyles; ++i) {
    for (std::size_t j = i + 1; j < kNumDefaultStyles; ++j) {
      const SeriesStyle a = default_style(i), b = default_style(j);
      const bool grey_differs = std::abs(luminance(a.color) - luminance(b.color)) >= kMinGreyDifference;
      const bool dash_differs = dash_pattern_px(a.line, a.width_px) != dash_pattern_px(b.line, b.width_px);
      EXPECT_TRUE(grey_differs || dash_differs)
          << "styles " << i << " and " << j << ": grey " << luminance(a.color) << " vs " << luminance(b.color);
      EXPECT_NE(a.color, b.color) << i << " " << j;
    }
  }
}

TEST(PlotStyle, FirstFourDefaultStylesAllHaveDifferentDashes) {
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j)
      EXPECT_NE(dash_pattern_px(default_style(i).line, 2.0), dash_pattern_px(default_style(j).line, 2.0));
}

TEST(PlotStyle, DefaultStylesAreReadableOnWhite) {
  for (std::size_t i = 0; i < kNumDefaultStyles; ++i) EXPECT_LT(luminance(default_style(i).color), 200.0) << i;
}

TEST(PlotStyle, DefaultCycleRepeats) {
  EXPECT_EQ(default_style(3).color, default_style(3 + kNumDefaultStyles).color);
  EXPECT_EQ(default_style(3).line, default_style(3 + kNumDefaultStyles).line);
}

TEST(PlotStyle, DashPatternsScaleWithWidth) {
  EXPECT_TRUE(dash_pattern_px(LineStyle::kSolid, 2.0).empty());
  EXPECT_TRUE(dash_pattern_px(LineStyle::kNone, 2.0).empty());
  for (LineStyle s : {LineStyle::kDashed, LineStyle::kDotted, LineStyle::kDashDot}) {
    const auto p2 = dash_pattern_px(s, 2.0), p4 = dash_pattern_px(s, 4.0);
    ASSERT_FALSE(p2.empty());
    ASSERT_EQ(p2.size() % 2, 0u);
    for (std::size_t k = 0; k < p2.size(); ++k) EXPECT_DOUBLE_EQ(p4[k], 2.0 * p2[k]);
  }
}

TEST(PlotStyle, HeightColormapGetsLighterMonotonically) {
  double prev = -1.0;
  for (int k = 0; k <= 100; ++k) {
    const double l = luminance(colormap_color(Colormap::kHeight, k / 100.0));
    EXPECT_GT(l, prev) << k;
    prev = l;
  }
  EXPECT_EQ(colormap_color(Colormap::kGrey, 0.0), (Color{0, 0, 0}));
  EXPECT_EQ(colormap_color(Colormap::kGrey, 1.0), (Color{255, 255, 255}));
  EXPECT_EQ(colormap_color(Colormap::kHeight, -3.0), colormap_color(Colormap::kHeight, 0.0));
  EXPECT_EQ(colormap_color(Colormap::kHeight, 7.0), colormap_color(Colormap::kHeight, 1.0));
}

TEST(PlotStyle, ColorScaleMapsItsEnds) {
  const ColorScale cs{-0.02, 0.04, Colormap::kHeight};
  EXPECT_EQ(cs.at(-0.02), colormap_color(Colormap::kHeight, 0.0));
  EXPECT_EQ(cs.at(0.04), colormap_color(Colormap::kHeight, 1.0));
  EXPECT_EQ(cs.at(0.01), colormap_color(Colormap::kHeight, 0.5));
}

TEST(PlotStyle, ValidationNamesTheField) {
  SeriesStyle s;
  s.width_px = 0.0;
  try {
    s.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("width_px"), std::string::npos) << e.what();
  }
  EXPECT_THROW((ColorScale{1.0, 1.0, Colormap::kGrey}.validate()), InputError);
  EXPECT_NO_THROW(default_style(5).validate());
}

}  // namespace
}  // namespace biped::plot

namespace biped::plot {
namespace {

TEST(PlotStyle, OverlayStylesKeepColourPerSeriesAndDashPerRun) {
  for (std::size_t series = 0; series < 4; ++series) {
    for (std::size_t run = 0; run < 4; ++run) {
      const SeriesStyle s = overlay_style(series, run);
      EXPECT_EQ(s.color, default_style(series).color);
      for (std::size_t other = run + 1; other < 4; ++other)
        EXPECT_NE(dash_pattern_px(s.line, s.width_px),
                  dash_pattern_px(overlay_style(series, other).line, s.width_px));
    }
    // Runs 4..7 repeat the dashes but add markers.
    EXPECT_NE(overlay_style(series, 5).marker, Marker::kNone);
    EXPECT_EQ(overlay_style(series, 1).marker, Marker::kNone);
  }
}

}  // namespace
}  // namespace biped::plot
