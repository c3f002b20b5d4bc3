// Colours, line styles, markers and colour scales of the plotting layer. Plain data, no OpenCV:
// callers of biped::plot never include OpenCV headers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace biped::plot {

/// An sRGB colour, 8 bits per channel (red, green, blue; not OpenCV's BGR order).
struct Color {
  std::uint8_t r = 0;  ///< red
  std::uint8_t g = 0;  ///< green
  std::uint8_t b = 0;  ///< blue
  /// Channel-wise equality.
  bool operator==(const Color& o) const { return r == o.r && g == o.g && b == o.b; }
  /// Channel-wise inequality.
  bool operator!=(const Color& o) const { return !(*this == o); }
};

/// Grey level [0, 255] a greyscale printer or cv::cvtColor(..., COLOR_BGR2GRAY) gives the colour
/// (ITU-R BT.601 weights on the gamma-encoded channels).
double luminance(const Color& c);

/// How a line is stroked. Dash lengths scale with the line width (see dash_pattern_px).
enum class LineStyle { kSolid, kDashed, kDotted, kDashDot, kNone };

/// Marker drawn at data points (for LineStyle::kNone at every point, else spaced along the line).
enum class Marker { kNone, kCircle, kSquare, kCross, kTriangle };

/// On/off lengths in pixels along the line, starting with "on"; empty for a solid line
/// (and for kNone, which draws no line at all).
std::vector<double> dash_pattern_px(LineStyle style, double width_px);

/// The look of one series (line, markers) or of a threshold line.
struct SeriesStyle {
  Color color{31, 58, 147};              ///< line and marker colour
  LineStyle line = LineStyle::kSolid;    ///< dash pattern
  double width_px = 2.0;                 ///< line thickness in pixels, [1, 20]
  Marker marker = Marker::kNone;         ///< marker shape
  double marker_size_px = 9.0;           ///< marker diameter / side in pixels, [2, 60]
  double marker_spacing_px = 70.0;       ///< arc length between markers on a line, [5, 10000]
  /// Throws biped::InputError naming the bad field.
  void validate() const;
};

/// Number of entries in the default cycle before it repeats.
constexpr std::size_t kNumDefaultStyles = 8;

/// The i-th default series style (cycles after kNumDefaultStyles). Any two of the cycle differ
/// in dash pattern or in luminance by at least 40 grey levels, so they stay distinct in
/// greyscale print; the second half also carries markers.
SeriesStyle default_style(std::size_t index);

/// Style for overlays of several runs (`biped plot --compare`): the colour says which
/// quantity (default colour of `series`), the dash pattern which run (solid, dashed, dotted,
/// dash-dot for runs 0..3; runs 4..7 add markers). Distinct in greyscale as long as the runs
/// differ, whatever the colours.
SeriesStyle overlay_style(std::size_t series, std::size_t run);

/// Named colour scales for filled shapes coloured by a value (terrain height, ...).
enum class Colormap {
  kHeight,  ///< dark blue -> teal -> green -> yellow, luminance strictly increasing
  kGrey,    ///< black -> white
};

/// Maps values in [min, max] to a colormap; values outside saturate, NaN gives mid grey.
struct ColorScale {
  double min = 0.0;                 ///< value at the low end (caller's unit)
  double max = 1.0;                 ///< value at the high end, > min
  Colormap map = Colormap::kHeight;  ///< colour scale used
  /// Colour of `value`.
  Color at(double value) const;
  /// Throws biped::InputError unless min < max, both finite.
  void validate() const;
};

/// Colour of fraction t in [0, 1] along a colormap (clamped).
Color colormap_color(Colormap map, double t);

}  // namespace biped::plot
