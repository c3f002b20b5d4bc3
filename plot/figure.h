// A small plotting layer drawn with OpenCV (the only folder that links it): a Figure holds a
// grid of Axes; each Axes collects items in data coordinates (lines, bands, spans, events,
// polygons, text) and is laid out and rasterised when the figure is rendered. The header is
// free of OpenCV types, so callers need not include or link OpenCV themselves.
//
// Pixel coordinates: origin at the top-left corner of the image, x to the right, y down, in
// pixels (subpixel precision as doubles). Data coordinates are the caller's (x right, y up).
// Rendering is deterministic: the same calls give byte-identical PNG files.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "plot/style.h"
#include "plot/ticks.h"

namespace biped::plot {

/// A point in image pixels (see the file comment for the convention).
struct PixelPoint {
  double x = 0.0;  ///< column, pixels from the left edge
  double y = 0.0;  ///< row, pixels from the top edge
};

/// An axis-aligned pixel rectangle: columns [x, x + width], rows [y, y + height] (the frame
/// lines lie on the outer columns / rows).
struct PixelRect {
  int x = 0;       ///< left column
  int y = 0;       ///< top row
  int width = 0;   ///< pixels
  int height = 0;  ///< pixels
  /// True if pixel (px, py) lies in the closed rectangle.
  bool contains(int px, int py) const {
    return px >= x && px <= x + width && py >= y && py <= y + height;
  }
};

/// A rendered image: 8-bit RGB, row-major, 3 bytes per pixel, no padding.
struct Image {
  int width = 0;                   ///< pixels
  int height = 0;                  ///< pixels
  std::vector<std::uint8_t> rgb;   ///< width * height * 3 bytes
  /// Colour of pixel (x, y); requires 0 <= x < width, 0 <= y < height.
  Color at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// Where the legend box goes. kAuto picks the inside corner covering the fewest data points;
/// kBelow puts it under the x-axis label, centred, in as many columns as fit the box width (the
/// space is reserved in the layout, so it never covers data).
enum class LegendLocation { kAuto, kUpperRight, kUpperLeft, kLowerLeft, kLowerRight, kNone, kBelow };

/// Which part of a text sits on its anchor point horizontally: its left end, middle or right end.
enum class HAlign { kLeft, kCenter, kRight };
/// Which part of a text sits on its anchor point vertically: the top of its capitals, half their
/// height (kCenter: the text is centred on the point), or its baseline.
enum class VAlign { kTop, kCenter, kBaseline };

/// A colour scale through explicit colours, for values whose ends mean something (e.g. red = all
/// fell, green = all walked): colors.front() at min, colors.back() at max, the others evenly spaced
/// in between, linear in sRGB between neighbours; values outside saturate, NaN gives mid grey.
struct ColorRamp {
  double min = 0.0;           ///< value at colors.front() (caller's unit)
  double max = 1.0;           ///< value at colors.back(), > min
  std::vector<Color> colors;  ///< at least 2
  /// Colour of `value`.
  Color at(double value) const;
  /// Throws biped::InputError unless min < max, both finite, and there are at least 2 colours.
  void validate() const;
};

/// Figure-wide settings.
struct FigureOptions {
  int width_px = 1600;             ///< image width, [320, 10000]
  int height_px = 900;             ///< image height, [240, 10000]
  double font_scale = 1.0;         ///< multiplies every text size, [0.5, 4]
  Color background{255, 255, 255};  ///< figure and legend background
  int png_compression = 6;         ///< zlib level for PNG output, [0, 9] (fixed => same bytes)
  /// Throws biped::InputError naming the bad field.
  void validate() const;
};

class Figure;

/// One subplot. Items are drawn in layers: spans, grid, fills (bands, polygons) in insertion
/// order, threshold lines and series in insertion order, events, text, frame, legend. Data
/// outside the axis limits is clipped to the plotting box.
class Axes {
 public:
  /// Title drawn above the plotting box.
  void set_title(const std::string& title);
  /// Axis label; drawn as "label [unit]" (unit omitted when empty). ASCII only (Hershey font).
  void set_xlabel(const std::string& label, const std::string& unit = "");
  /// See set_xlabel.
  void set_ylabel(const std::string& label, const std::string& unit = "");
  /// Fixes the x limits (data unit); min < max, finite. Default: automatic from the data.
  void set_xlim(double min, double max);
  /// Fixes the y limits; see set_xlim.
  void set_ylim(double min, double max);
  /// One data unit has the same pixel length on both axes (x-z sole paths, top views); the
  /// limits are widened around their centre to achieve it.
  void set_equal_aspect(bool equal);
  /// Light grid lines at the ticks (default on).
  void set_grid(bool on);
  /// Legend placement (default kAuto). Only items with a non-empty name appear.
  void set_legend(LegendLocation where);
  /// Fixed x ticks instead of automatic ones: a tick at each data value, labelled with the label
  /// of the same index (categories, heat-map cell centres). Values finite and strictly
  /// increasing, sizes equal (else biped::InputError); empty lists: no x ticks. Ticks outside the
  /// limits are not drawn. ASCII labels (Hershey font).
  void set_xticks(const std::vector<double>& values, const std::vector<std::string>& labels);
  /// Fixed y ticks; see set_xticks. The left margin grows with the widest label.
  void set_yticks(const std::vector<double>& values, const std::vector<std::string>& labels);

  /// A line through (x[i], y[i]); NaN in either leaves a gap. Sizes must match. The style is
  /// the next default style of this Axes unless given.
  void plot(const std::vector<double>& x, const std::vector<double>& y, const std::string& name,
            const std::optional<SeriesStyle>& style = std::nullopt);
  /// Markers only at every point (style.line forced to kNone; marker kCircle if none given).
  void scatter(const std::vector<double>& x, const std::vector<double>& y, const std::string& name,
               const std::optional<SeriesStyle>& style = std::nullopt);
  /// A horizontal line across the whole box at data y (thresholds).
  void hline(double y, const std::string& name, const SeriesStyle& style);
  /// Fills between y_low[i] and y_high[i] over x[i] with `color` at opacity alpha in [0, 1];
  /// NaN splits the band.
  void band(const std::vector<double>& x, const std::vector<double>& y_low,
            const std::vector<double>& y_high, const std::string& name, const Color& color,
            double alpha = 0.25);
  /// Shades x in [x0, x1] over the full height (support phases), opacity alpha in [0, 1].
  void vspan(double x0, double x1, const std::string& name, const Color& color, double alpha = 0.15);
  /// A thin vertical line at x with a small label near the top (contact events). Labels that
  /// would overlap are staggered downward.
  void event(double x, const std::string& label, const Color& color = {90, 90, 90},
             LineStyle line = LineStyle::kDashed);
  /// A filled polygon with vertices (x[i], y[i]); alpha 1 is opaque; `edge` draws the outline
  /// (1 px) when given.
  void polygon(const std::vector<double>& x, const std::vector<double>& y, const std::string& name,
               const Color& fill, double alpha = 1.0, const std::optional<Color>& edge = std::nullopt);
  /// An axis-aligned rectangle [x0, x1] x [y0, y1]; see polygon.
  void rectangle(double x0, double y0, double x1, double y1, const std::string& name,
                 const Color& fill, double alpha = 1.0, const std::optional<Color>& edge = std::nullopt);
  /// Text anchored at data (x, y), clipped to the box; by default the left end of its baseline
  /// sits on the point, (kCenter, kCenter) centres it there.
  void text(double x, double y, const std::string& text, const Color& color = {0, 0, 0},
            HAlign halign = HAlign::kLeft, VAlign valign = VAlign::kBaseline);
  /// A vertical colour bar right of the box for `scale`, labelled "label [unit]".
  void colorbar(const ColorScale& scale, const std::string& label, const std::string& unit = "");

  /// Data-to-pixel mapping of the last layout (Figure::layout or render). Throws
  /// std::logic_error before the first layout.
  PixelPoint to_pixel(double x, double y) const;
  /// The plotting box in pixels after layout.
  PixelRect box() const;
  /// Limits after layout (automatic or fixed, widened for equal aspect).
  Range x_range() const;
  /// See x_range.
  Range y_range() const;
  /// Ticks after layout.
  const Ticks& x_ticks() const;
  /// See x_ticks.
  const Ticks& y_ticks() const;
  /// Where the legend box went after layout (width 0 if none).
  PixelRect legend_box() const;

 private:
  friend class Figure;
  friend struct AxesRenderer;

  /// One drawable in data coordinates; `kind` says which fields are used.
  struct Item {
    enum class Kind { kLine, kHLine, kBand, kSpan, kEvent, kPolygon, kText };
    Kind kind = Kind::kLine;
    std::string name;          ///< legend entry (empty: none); text of kText / kEvent label
    std::vector<double> x;     ///< x values (kSpan: x0, x1; kEvent: x)
    std::vector<double> y;     ///< y values (kBand: lower bound; kHLine: y)
    std::vector<double> y2;    ///< kBand: upper bound
    SeriesStyle style;         ///< lines and markers
    Color color;               ///< fills, spans, text, events
    double alpha = 1.0;        ///< fill opacity
    std::optional<Color> edge; ///< polygon outline
    HAlign halign = HAlign::kLeft;        ///< kText: horizontal anchor
    VAlign valign = VAlign::kBaseline;    ///< kText: vertical anchor
  };
  /// Result of the last layout.
  struct Layout {
    bool valid = false;
    PixelRect cell;    ///< the grid cell of this Axes
    PixelRect box;     ///< plotting box
    PixelRect legend;  ///< legend box (width 0: none)
    int legend_cols = 1;  ///< entries are laid out row by row in this many columns
    Range x;   ///< x limits
    Range y;   ///< y limits
    Ticks xt;  ///< x ticks
    Ticks yt;  ///< y ticks
  };

  void require_layout() const;
  SeriesStyle next_style();

  std::string title_;
  std::string xlabel_;
  std::string ylabel_;
  std::optional<Range> xlim_;
  std::optional<Range> ylim_;
  std::optional<Ticks> xticks_;  ///< fixed x ticks (step unused)
  std::optional<Ticks> yticks_;  ///< fixed y ticks (step unused)
  bool equal_aspect_ = false;
  bool grid_ = true;
  LegendLocation legend_ = LegendLocation::kAuto;
  std::size_t next_style_ = 0;
  std::optional<ColorScale> colorbar_;
  std::string colorbar_label_;
  std::vector<Item> items_;
  Layout layout_;
};

/// A grid of rows x cols Axes with an optional figure title.
class Figure {
 public:
  /// rows, cols in [1, 8]; throws biped::InputError otherwise or for invalid options.
  Figure(int rows, int cols, const FigureOptions& options = {});
  /// Subplot in row r, column c (0-based, row 0 at the top). Throws std::out_of_range.
  Axes& axes(int r, int c);
  /// Title centred above all subplots.
  void set_title(const std::string& title);
  /// One colour bar for every subplot (e.g. heat maps side by side on one scale), right of the
  /// grid: the grid narrows by the bar's width, so all subplot boxes keep the same size. It spans
  /// the plotting boxes from the top of the first row to the bottom of the last and is labelled
  /// "label [unit]". Throws biped::InputError for an invalid ramp.
  void set_colorbar(const ColorRamp& ramp, const std::string& label, const std::string& unit = "");
  /// Relative heights of the rows (default: all equal), e.g. {2, 1}: the first row gets two
  /// thirds of the height below the title. One positive finite weight per row, else
  /// biped::InputError.
  void set_row_heights(const std::vector<double>& weights);
  /// The shared colour bar's gradient in pixels after layout (width 0 if none).
  PixelRect colorbar_box() const { return colorbar_box_; }
  /// Computes limits, ticks and boxes of every Axes (render does this too).
  void layout();
  /// Lays out and draws the figure.
  Image render();
  /// PNG bytes of render(), compressed with options.png_compression (no time stamp).
  std::vector<std::uint8_t> encode_png();
  /// Writes encode_png() to `path`; throws biped::InputError naming the path on failure.
  void save_png(const std::string& path);
  /// The options given at construction.
  const FigureOptions& options() const { return options_; }

 private:
  int rows_;
  int cols_;
  FigureOptions options_;
  std::string title_;
  std::vector<Axes> axes_;
  std::vector<double> row_heights_;  ///< relative row heights (empty: equal)
  std::optional<ColorRamp> colorbar_;
  std::string colorbar_label_;
  PixelRect colorbar_box_;
};

/// PNG bytes of `image` at zlib level `compression` in [0, 9] (no time stamp: the same image
/// gives the same bytes). Throws biped::InputError for a bad level or an inconsistent image.
std::vector<std::uint8_t> encode_png(const Image& image, int compression = 6);

/// The images stacked top to bottom, left-aligned; narrower ones are padded on the right with
/// `background`. An empty list gives an empty image.
Image stack_images(const std::vector<Image>& images, const Color& background = {255, 255, 255});

/// Writes `bytes` to `path` (created or truncated); throws biped::InputError naming the path.
void write_file(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace biped::plot
