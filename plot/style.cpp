#include "plot/style.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "base/input_error.h"

namespace biped::plot {

double luminance(const Color& c) { return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b; }

std::vector<double> dash_pattern_px(LineStyle style, double width_px) {
  // Lengths chosen for width 2 px and scaled, so thick lines keep their rhythm.
  const double k = std::max(width_px, 1.0) / 2.0;
  switch (style) {
    case LineStyle::kSolid:
    case LineStyle::kNone:
      return {};
    case LineStyle::kDashed:
      return {14.0 * k, 7.0 * k};
    case LineStyle::kDotted:
      return {1.0 * k, 6.0 * k};
    case LineStyle::kDashDot:
      return {14.0 * k, 5.0 * k, 1.0 * k, 5.0 * k};
  }
  return {};
}

namespace {

void require_range(const char* field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream os;
    os << "plot: " << field << " = " << value << " is outside [" << lo << ", " << hi << "]";
    throw InputError(os.str());
  }
}

}  // namespace

void SeriesStyle::validate() const {
  require_range("SeriesStyle.width_px", width_px, 1.0, 20.0);
  require_range("SeriesStyle.marker_size_px", marker_size_px, 2.0, 60.0);
  require_range("SeriesStyle.marker_spacing_px", marker_spacing_px, 5.0, 10000.0);
}

SeriesStyle default_style(std::size_t index) {
  // Line style cycles with period 4; the colours are picked so that entries sharing a dash
  // pattern (i and i+4) are at least 40 grey levels apart (checked by the tests).
  static constexpr std::array<Color, kNumDefaultStyles> kColors{{
      {31, 58, 147},    // dark blue      L ~ 60
      {230, 159, 0},    // orange         L ~ 162
      {0, 158, 115},    // bluish green   L ~ 106
      {213, 94, 0},     // vermilion      L ~ 119
      {0, 0, 0},        // black          L 0
      {136, 34, 85},    // wine           L ~ 70
      {86, 180, 233},   // sky blue       L ~ 158
      {100, 50, 10},    // dark brown     L ~ 60
  }};
  static constexpr std::array<LineStyle, 4> kLines{LineStyle::kSolid, LineStyle::kDashed,
                                                   LineStyle::kDotted, LineStyle::kDashDot};
  static constexpr std::array<Marker, 4> kMarkers{Marker::kCircle, Marker::kSquare,
                                                  Marker::kTriangle, Marker::kCross};
  const std::size_t i = index % kNumDefaultStyles;
  SeriesStyle s;
  s.color = kColors[i];
  s.line = kLines[i % 4];
  s.marker = i >= 4 ? kMarkers[i % 4] : Marker::kNone;
  return s;
}

SeriesStyle overlay_style(std::size_t series, std::size_t run) {
  static constexpr std::array<LineStyle, 4> kLines{LineStyle::kSolid, LineStyle::kDashed,
                                                   LineStyle::kDotted, LineStyle::kDashDot};
  static constexpr std::array<Marker, 4> kMarkers{Marker::kCircle, Marker::kSquare,
                                                  Marker::kTriangle, Marker::kCross};
  SeriesStyle s = default_style(series);
  const std::size_t r = run % kNumDefaultStyles;
  s.line = kLines[r % 4];
  s.marker = r >= 4 ? kMarkers[r % 4] : Marker::kNone;
  return s;
}

Color colormap_color(Colormap map, double t) {
  if (std::isnan(t)) return {128, 128, 128};
  t = std::min(std::max(t, 0.0), 1.0);
  if (map == Colormap::kGrey) {
    const auto v = static_cast<std::uint8_t>(std::lround(255.0 * t));
    return {v, v, v};
  }
  // Own control points, luminance strictly increasing (35, 91, 130, 181, 226), so the scale
  // reads the same in greyscale.
  static constexpr std::array<std::array<double, 3>, 5> kPts{{
      {20, 30, 100}, {30, 110, 150}, {60, 170, 110}, {170, 210, 60}, {250, 235, 120}}};
  const double x = t * (kPts.size() - 1);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(x), kPts.size() - 2);
  const double f = x - static_cast<double>(k);
  auto ch = [&](int c) {
    return static_cast<std::uint8_t>(std::lround(kPts[k][c] + f * (kPts[k + 1][c] - kPts[k][c])));
  };
  return {ch(0), ch(1), ch(2)};
}

Color ColorScale::at(double value) const {
  if (std::isnan(value)) return colormap_color(map, std::nan(""));
  return colormap_color(map, (value - min) / (max - min));
}

void ColorScale::validate() const {
  if (!(std::isfinite(min) && std::isfinite(max) && min < max)) {
    std::ostringstream os;
    os << "plot: ColorScale min = " << min << ", max = " << max
       << " must be finite with min < max";
    throw InputError(os.str());
  }
}

}  // namespace biped::plot
