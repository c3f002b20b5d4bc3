#include "plot/figure.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "base/input_error.h"

namespace biped::plot {

namespace {

// Fixed-point precision handed to OpenCV's drawing functions (coordinates * 16).
constexpr int kShift = 4;
constexpr double kOne = 1 << kShift;

cv::Scalar bgr(const Color& c) { return cv::Scalar(c.b, c.g, c.r); }

cv::Point fixed(double x, double y) {
  return cv::Point(static_cast<int>(std::lround(x * kOne)), static_cast<int>(std::lround(y * kOne)));
}

bool finite2(double a, double b) { return std::isfinite(a) && std::isfinite(b); }

std::string with_unit(const std::string& label, const std::string& unit) {
  if (unit.empty()) return label;
  if (label.empty()) return "[" + unit + "]";
  return label + " [" + unit + "]";
}

void require_range(const char* field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream os;
    os << "plot: " << field << " = " << value << " is outside [" << lo << ", " << hi << "]";
    throw InputError(os.str());
  }
}

void require_alpha(const char* what, double alpha) { require_range(what, alpha, 0.0, 1.0); }

void require_same_size(const char* what, std::size_t a, std::size_t b) {
  if (a != b) {
    std::ostringstream os;
    os << "plot: " << what << ": sizes differ (" << a << " and " << b << ")";
    throw InputError(os.str());
  }
}

// ---------------------------------------------------------------------------------------------
// Text.

/// A font: Hershey simplex at a scale and stroke thickness.
struct Font {
  double scale = 0.55;
  int thickness = 1;
};

/// Width and cap height of `s` in pixels.
cv::Size text_size(const std::string& s, const Font& f) {
  int baseline = 0;
  return cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, f.scale, f.thickness, &baseline);
}

/// Left end of the baseline of `s` anchored at (x, y) with the given alignment.
cv::Point2d text_origin(const std::string& s, double x, double y, HAlign ha, VAlign va, const Font& f) {
  const cv::Size sz = text_size(s, f);
  double ox = x;
  if (ha == HAlign::kCenter) ox -= 0.5 * sz.width;
  if (ha == HAlign::kRight) ox -= sz.width;
  double oy = y;
  if (va == VAlign::kTop) oy += sz.height;
  if (va == VAlign::kCenter) oy += 0.5 * sz.height;
  return {ox, oy};
}

/// Draws `s` anchored at (x, y) (pixels of `img`).
void put_text(cv::Mat& img, const std::string& s, double x, double y, HAlign ha, VAlign va,
              const Font& f, const Color& color) {
  if (s.empty()) return;
  const cv::Point2d o = text_origin(s, x, y, ha, va, f);
  const double ox = o.x, oy = o.y;
  cv::putText(img, s, cv::Point(static_cast<int>(std::lround(ox)), static_cast<int>(std::lround(oy))),
              cv::FONT_HERSHEY_SIMPLEX, f.scale, bgr(color), f.thickness, cv::LINE_AA);
}

/// Draws `s` rotated 90 degrees counter-clockwise (reading bottom to top), centred on (cx, cy).
void put_text_vertical(cv::Mat& img, const std::string& s, double cx, double cy, const Font& f,
                       const Color& color) {
  if (s.empty()) return;
  int baseline = 0;
  const cv::Size sz = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, f.scale, f.thickness, &baseline);
  cv::Mat mask(sz.height + baseline + 4, sz.width + 4, CV_8UC1, cv::Scalar(0));
  cv::putText(mask, s, cv::Point(2, sz.height + 2), cv::FONT_HERSHEY_SIMPLEX, f.scale, cv::Scalar(255),
              f.thickness, cv::LINE_AA);
  cv::Mat rot;
  cv::rotate(mask, rot, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = static_cast<int>(std::lround(cx - 0.5 * rot.cols));
  const int y0 = static_cast<int>(std::lround(cy - 0.5 * rot.rows));
  for (int r = 0; r < rot.rows; ++r) {
    const int yy = y0 + r;
    if (yy < 0 || yy >= img.rows) continue;
    for (int c = 0; c < rot.cols; ++c) {
      const int xx = x0 + c;
      if (xx < 0 || xx >= img.cols) continue;
      const int m = rot.at<std::uint8_t>(r, c);
      if (m == 0) continue;
      cv::Vec3b& px = img.at<cv::Vec3b>(yy, xx);
      const int col[3] = {color.b, color.g, color.r};
      for (int k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>((px[k] * (255 - m) + col[k] * m + 127) / 255);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Geometry: clipping in pixel space before handing integer coordinates to OpenCV.

/// An axis-aligned rectangle in (double) pixels.
struct Box {
  double x0, y0, x1, y1;
};

/// Liang-Barsky: the parameter interval [t0, t1] of p + t (q - p) inside `b`; false if empty.
bool clip_segment(const cv::Point2d& p, const cv::Point2d& q, const Box& b, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const double dx = q.x - p.x;
  const double dy = q.y - p.y;
  const double ps[4] = {-dx, dx, -dy, dy};
  const double qs[4] = {p.x - b.x0, b.x1 - p.x, p.y - b.y0, b.y1 - p.y};
  for (int i = 0; i < 4; ++i) {
    if (ps[i] == 0.0) {
      if (qs[i] < 0.0) return false;
      continue;
    }
    const double r = qs[i] / ps[i];
    if (ps[i] < 0.0) {
      t0 = std::max(t0, r);
    } else {
      t1 = std::min(t1, r);
    }
    if (t0 > t1) return false;
  }
  return true;
}

/// Sutherland-Hodgman clipping of a (possibly non-convex) polygon to `b`.
std::vector<cv::Point2d> clip_polygon(const std::vector<cv::Point2d>& poly, const Box& b) {
  std::vector<cv::Point2d> out = poly;
  for (int edge = 0; edge < 4 && !out.empty(); ++edge) {
    auto inside = [&](const cv::Point2d& p) {
      switch (edge) {
        case 0: return p.x >= b.x0;
        case 1: return p.x <= b.x1;
        case 2: return p.y >= b.y0;
        default: return p.y <= b.y1;
      }
    };
    auto cross = [&](const cv::Point2d& p, const cv::Point2d& q) {
      double t = 0.0;
      switch (edge) {
        case 0: t = (b.x0 - p.x) / (q.x - p.x); break;
        case 1: t = (b.x1 - p.x) / (q.x - p.x); break;
        case 2: t = (b.y0 - p.y) / (q.y - p.y); break;
        default: t = (b.y1 - p.y) / (q.y - p.y); break;
      }
      return p + t * (q - p);
    };
    std::vector<cv::Point2d> in = std::move(out);
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
      const cv::Point2d& cur = in[i];
      const cv::Point2d& prev = in[(i + in.size() - 1) % in.size()];
      if (inside(cur)) {
        if (!inside(prev)) out.push_back(cross(prev, cur));
        out.push_back(cur);
      } else if (inside(prev)) {
        out.push_back(cross(prev, cur));
      }
    }
  }
  return out;
}

/// Fills polygons (pixel coordinates of `img`) with colour at opacity alpha, anti-aliased.
void fill_polygons(cv::Mat& img, const std::vector<std::vector<cv::Point2d>>& polys, const Color& color,
                   double alpha) {
  const Box lim{-2.0, -2.0, img.cols + 1.0, img.rows + 1.0};
  std::vector<std::vector<cv::Point>> pts;
  double bx0 = std::numeric_limits<double>::infinity(), by0 = bx0, bx1 = -bx0, by1 = -bx0;
  for (const auto& p : polys) {
    const auto clipped = clip_polygon(p, lim);
    if (clipped.size() < 3) continue;
    std::vector<cv::Point> v;
    for (const auto& q : clipped) {
      v.push_back(fixed(q.x, q.y));
      bx0 = std::min(bx0, q.x);
      by0 = std::min(by0, q.y);
      bx1 = std::max(bx1, q.x);
      by1 = std::max(by1, q.y);
    }
    pts.push_back(std::move(v));
  }
  if (pts.empty() || alpha <= 0.0) return;
  if (alpha >= 1.0) {
    cv::fillPoly(img, pts, bgr(color), cv::LINE_AA, kShift);
    return;
  }
  const cv::Rect bb = cv::Rect(static_cast<int>(std::floor(bx0)) - 1, static_cast<int>(std::floor(by0)) - 1,
                               static_cast<int>(std::ceil(bx1 - bx0)) + 3, static_cast<int>(std::ceil(by1 - by0)) + 3) &
                      cv::Rect(0, 0, img.cols, img.rows);
  if (bb.empty()) return;
  cv::Mat sub = img(bb);
  cv::Mat overlay = sub.clone();
  for (auto& v : pts)
    for (auto& q : v) q -= cv::Point(bb.x << kShift, bb.y << kShift);
  cv::fillPoly(overlay, pts, bgr(color), cv::LINE_AA, kShift);
  cv::addWeighted(overlay, alpha, sub, 1.0 - alpha, 0.0, sub);
}

/// Draws a straight segment (pixel coordinates of `img`), anti-aliased.
void segment(cv::Mat& img, const cv::Point2d& a, const cv::Point2d& b, const Color& color, double width) {
  cv::line(img, fixed(a.x, a.y), fixed(b.x, b.y), bgr(color), std::max(1, static_cast<int>(std::lround(width))),
           cv::LINE_AA, kShift);
}

/// Walks a dash pattern along a polyline: which part of the pattern we are in.
struct DashState {
  const std::vector<double>* pattern = nullptr;
  std::size_t index = 0;
  double remaining = 0.0;
  explicit DashState(const std::vector<double>& p) : pattern(&p), remaining(p.empty() ? 0.0 : p[0]) {}
  bool on() const { return index % 2 == 0; }
  double period() const {
    double s = 0.0;
    for (double v : *pattern) s += v;
    return s;
  }
  void next() {
    index = (index + 1) % pattern->size();
    remaining = (*pattern)[index];
  }
  /// Advances by d pixels without drawing.
  void advance(double d) {
    if (pattern->empty() || !(d > 0.0)) return;
    const double per = period();
    if (d > per) d = std::fmod(d, per);
    while (d > 0.0) {
      if (d < remaining) {
        remaining -= d;
        return;
      }
      d -= remaining;
      next();
    }
  }
};

/// Strokes a polyline of pixel points (NaN entries break it) with a style, clipped to `clip`.
void stroke(cv::Mat& img, const std::vector<cv::Point2d>& pts, const SeriesStyle& style, const Box& clip) {
  const std::vector<double> pattern = dash_pattern_px(style.line, style.width_px);
  if (style.line == LineStyle::kNone) return;
  DashState dash(pattern);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d& p = pts[i - 1];
    const cv::Point2d& q = pts[i];
    if (!finite2(p.x, p.y) || !finite2(q.x, q.y)) {
      dash = DashState(pattern);  // a gap restarts the pattern
      continue;
    }
    const double len = std::hypot(q.x - p.x, q.y - p.y);
    double t0 = 0.0, t1 = 0.0;
    const bool visible = clip_segment(p, q, clip, t0, t1);
    if (pattern.empty()) {
      if (visible) segment(img, p + t0 * (q - p), p + t1 * (q - p), style.color, style.width_px);
      continue;
    }
    if (!visible) {
      dash.advance(len);
      continue;
    }
    dash.advance(t0 * len);
    double pos = t0 * len;
    const double end = t1 * len;
    const cv::Point2d dir = len > 0.0 ? (q - p) / len : cv::Point2d(0.0, 0.0);
    while (pos < end) {
      const double piece = std::min(dash.remaining, end - pos);
      if (dash.on() && piece > 0.0) segment(img, p + pos * dir, p + (pos + piece) * dir, style.color, style.width_px);
      pos += piece;
      dash.remaining -= piece;
      if (dash.remaining <= 1e-9) dash.next();
    }
    dash.advance((1.0 - t1) * len);
  }
}

/// Draws one marker centred on pixel c.
void marker(cv::Mat& img, const cv::Point2d& c, const SeriesStyle& s) {
  const double r = 0.5 * s.marker_size_px;
  const int w = std::max(1, static_cast<int>(std::lround(0.75 * s.width_px)));
  const cv::Scalar col = bgr(s.color);
  switch (s.marker) {
    case Marker::kNone:
      return;
    case Marker::kCircle:
      cv::circle(img, fixed(c.x, c.y), static_cast<int>(std::lround(r * kOne)), col, w, cv::LINE_AA, kShift);
      return;
    case Marker::kSquare:
      cv::rectangle(img, fixed(c.x - r, c.y - r), fixed(c.x + r, c.y + r), col, w, cv::LINE_AA, kShift);
      return;
    case Marker::kCross:
      cv::line(img, fixed(c.x - r, c.y - r), fixed(c.x + r, c.y + r), col, w, cv::LINE_AA, kShift);
      cv::line(img, fixed(c.x - r, c.y + r), fixed(c.x + r, c.y - r), col, w, cv::LINE_AA, kShift);
      return;
    case Marker::kTriangle: {
      const std::vector<cv::Point> tri{fixed(c.x, c.y - r * 1.1), fixed(c.x + r, c.y + r * 0.8),
                                       fixed(c.x - r, c.y + r * 0.8)};
      cv::polylines(img, std::vector<std::vector<cv::Point>>{tri}, true, col, w, cv::LINE_AA, kShift);
      return;
    }
  }
}

/// Markers along a polyline: at every point for LineStyle::kNone, else every marker_spacing_px
/// of arc length (starting with the first point). Only points inside `clip` get one.
void markers(cv::Mat& img, const std::vector<cv::Point2d>& pts, const SeriesStyle& s, const Box& clip) {
  if (s.marker == Marker::kNone) return;
  double since = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const cv::Point2d& p = pts[i];
    if (!finite2(p.x, p.y)) continue;
    if (i > 0 && finite2(pts[i - 1].x, pts[i - 1].y)) since += std::hypot(p.x - pts[i - 1].x, p.y - pts[i - 1].y);
    const bool due = s.line == LineStyle::kNone || since >= s.marker_spacing_px;
    if (!due) continue;
    if (p.x < clip.x0 || p.x > clip.x1 || p.y < clip.y0 || p.y > clip.y1) continue;
    marker(img, p, s);
    since = 0.0;
  }
}

// ---------------------------------------------------------------------------------------------
// Colour bars (of one Axes, or shared by a Figure).

/// Fonts and sizes of a colour bar at font scale fs (the Axes' tick and label fonts).
struct ColorbarLook {
  double fs = 1.0;
  Font tick_font() const { return {0.55 * fs, 1}; }
  Font label_font() const { return {0.62 * fs, 1}; }
  int tick_len() const { return static_cast<int>(std::lround(6 * fs)); }
  int bar_width() const { return static_cast<int>(std::lround(18 * fs)); }

  /// Width of the ticks and the label right of the bar, in pixels.
  int annotation_width(const Range& values, const std::string& label) const {
    const Ticks t = nice_ticks(values, 5);
    int w = 0;
    for (const auto& l : t.labels) w = std::max(w, text_size(l, tick_font()).width);
    w += tick_len() + 4;
    if (!label.empty()) w += 8 + text_size(label, label_font()).height + 6;
    return w;
  }

  /// Draws the bar in columns [x0, x0 + bar_width()] and rows [y0, y0 + height]: `color_at(t)`
  /// with t = 0 at the bottom and 1 at the top, ticks of `values` and the label (read bottom to
  /// top) right of it.
  void draw(cv::Mat& img, int x0, int y0, int height, const std::function<Color(double)>& color_at,
            const Range& values, const std::string& label) const {
    const int x1 = x0 + bar_width();
    for (int r = 0; r <= height; ++r) {
      const double t = 1.0 - static_cast<double>(r) / height;
      cv::line(img, cv::Point(x0, y0 + r), cv::Point(x1, y0 + r), bgr(color_at(t)), 1, cv::LINE_8);
    }
    const Color ink{40, 40, 40};
    cv::rectangle(img, cv::Point(x0, y0), cv::Point(x1, y0 + height), bgr(ink), 1, cv::LINE_8);
    const Ticks t = nice_ticks(values, 5);
    int w = 0;
    for (std::size_t i = 0; i < t.values.size(); ++i) {
      const double y = y0 + height - (t.values[i] - values.min) / values.span() * height;
      segment(img, {x1 + 0.0, y}, {x1 + static_cast<double>(tick_len()), y}, ink, 1);
      put_text(img, t.labels[i], x1 + tick_len() + 4, y, HAlign::kLeft, VAlign::kCenter, tick_font(), ink);
      w = std::max(w, text_size(t.labels[i], tick_font()).width);
    }
    const int lh = text_size("Ag", label_font()).height;
    put_text_vertical(img, label, x1 + tick_len() + 4 + w + 8 + 0.5 * lh + 2, y0 + 0.5 * height, label_font(),
                      ink);
  }
};

/// The fixed ticks `t` inside `r` (with a tolerance of 1e-9 of the span); step: the smallest
/// distance between two of them (the span if fewer than two).
Ticks fixed_ticks_in(const Ticks& t, const Range& r) {
  Ticks out;
  const double tol = 1e-9 * r.span();
  for (std::size_t i = 0; i < t.values.size(); ++i) {
    if (t.values[i] < r.min - tol || t.values[i] > r.max + tol) continue;
    out.values.push_back(t.values[i]);
    out.labels.push_back(t.labels[i]);
  }
  out.step = r.span();
  for (std::size_t i = 1; i < out.values.size(); ++i)
    out.step = std::min(out.step, out.values[i] - out.values[i - 1]);
  return out;
}

/// Margins between a grid cell and its plotting box, in pixels.
struct Margins {
  int left = 0, right = 0, top = 0, bottom = 0;
};

}  // namespace

// -----------------------------------------------------------------------------------------------
// The renderer: layout and drawing of one Axes (a friend of Axes).

struct AxesRenderer {
  const FigureOptions& opt;
  Axes& ax;

  double fs() const { return opt.font_scale; }
  Font tick_font() const { return {0.55 * fs(), 1}; }
  Font label_font() const { return {0.62 * fs(), 1}; }
  Font title_font() const { return {0.70 * fs(), 2}; }
  Font small_font() const { return {0.45 * fs(), 1}; }
  Font legend_font() const { return {0.52 * fs(), 1}; }
  int tick_len() const { return static_cast<int>(std::lround(6 * fs())); }
  int pad() const { return static_cast<int>(std::lround(12 * fs())); }
  int cbar_width() const { return static_cast<int>(std::lround(18 * fs())); }
  int cbar_gap() const { return static_cast<int>(std::lround(16 * fs())); }

  using Item = Axes::Item;
  using Kind = Axes::Item::Kind;

  /// Finite extent of the data along x (axis 0) or y (axis 1); false if there is none.
  bool extent(int axis, double& lo, double& hi) const {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    auto take = [&](double v) {
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    };
    for (const Item& it : ax.items_) {
      const bool has_x = it.kind != Kind::kHLine;
      const bool has_y = it.kind != Kind::kSpan && it.kind != Kind::kEvent;
      if (axis == 0 && has_x)
        for (double v : it.x) take(v);
      if (axis == 1 && has_y) {
        for (double v : it.y) take(v);
        for (double v : it.y2) take(v);
      }
    }
    return lo <= hi;
  }

  Range auto_range(int axis, int target) const {
    double lo = 0.0, hi = 1.0;
    if (!extent(axis, lo, hi)) return {0.0, 1.0};
    return nice_limits(lo, hi, target, axis == 0 ? 0.0 : 0.04);
  }

  /// Widens the ranges about their centres so both axes have the same pixels per unit.
  static void equalise(Range& x, Range& y, const PixelRect& box) {
    const double sx = box.width / x.span();
    const double sy = box.height / y.span();
    const double s = std::min(sx, sy);
    auto widen = [](Range& r, double new_span) {
      const double c = 0.5 * (r.min + r.max);
      r.min = c - 0.5 * new_span;
      r.max = c + 0.5 * new_span;
    };
    widen(x, box.width / s);
    widen(y, box.height / s);
  }

  int max_label_width(const Ticks& t, const Font& f) const {
    int w = 0;
    for (const auto& l : t.labels) w = std::max(w, text_size(l, f).width);
    return w;
  }

  /// Ticks of a y range: about `target`, but at least 3 labelled ticks (a range that is not a
  /// multiple of the nice step, e.g. after head room for the legend, can hold only one).
  static Ticks y_ticks_for(const Range& r, int target) {
    Ticks t = nice_ticks(r, target);
    for (int k = target + 1; t.values.size() < 3 && k <= 4 * target + 8; ++k) t = nice_ticks(r, k);
    return t;
  }

  /// x ticks of a range: the fixed ones, else about `target` nice ones.
  Ticks x_ticks_for(const Range& r, int target) const {
    return ax.xticks_ ? fixed_ticks_in(*ax.xticks_, r) : nice_ticks(r, target);
  }
  /// y ticks of a range: the fixed ones, else see y_ticks_for.
  Ticks y_ticks_of(const Range& r, int target) const {
    return ax.yticks_ ? fixed_ticks_in(*ax.yticks_, r) : y_ticks_for(r, target);
  }

  /// Ranges and ticks for a given plotting box.
  void ranges_for_box(const PixelRect& box, Axes::Layout& L) const {
    int tx = std::clamp(static_cast<int>(box.width / (100.0 * fs())), 2, 10);
    const int ty = std::clamp(static_cast<int>(box.height / (60.0 * fs())), 2, 10);
    for (;; --tx) {
      L.x = ax.xlim_ ? *ax.xlim_ : auto_range(0, tx);
      L.y = ax.ylim_ ? *ax.ylim_ : auto_range(1, ty);
      if (ax.equal_aspect_) equalise(L.x, L.y, box);
      L.xt = x_ticks_for(L.x, tx);
      L.yt = y_ticks_of(L.y, ty);
      if (ax.xticks_) break;  // the caller chose them
      // x labels must not touch: spacing in pixels larger than the widest label plus a gap.
      const double spacing = L.xt.step * box.width / L.x.span();
      if (tx <= 2 || spacing >= max_label_width(L.xt, tick_font()) + 16.0 * fs()) break;
    }
  }

  int colorbar_extra() const {
    if (!ax.colorbar_) return 0;
    return cbar_gap() + cbar_width() +
           ColorbarLook{fs()}.annotation_width({ax.colorbar_->min, ax.colorbar_->max}, ax.colorbar_label_);
  }

  int event_row_h() const {
    return text_size("Ag", small_font()).height + static_cast<int>(std::lround(8 * fs()));
  }

  /// Row (0 = nearest the box) of each event's label in the strip above the box, -1 for an
  /// event without label or outside the x range. Labels that would overlap go one row up.
  std::vector<int> event_label_rows() const {
    std::vector<int> rows_of;
    std::vector<std::vector<std::pair<double, double>>> rows;
    const Axes::Layout& L = ax.layout_;
    for (const Item& it : ax.items_) {
      if (it.kind != Kind::kEvent) continue;
      if (it.name.empty() || !(it.x[0] >= L.x.min && it.x[0] <= L.x.max)) {
        rows_of.push_back(-1);
        continue;
      }
      const double x = px(it.x[0], 0).x;
      const double w = text_size(it.name, small_font()).width;
      const bool flip = event_label_flipped(x, w);
      const double lx0 = flip ? x - 4 - w - 6 : x - 2, lx1 = flip ? x + 2 : x + 4 + w + 6;
      std::size_t r = 0;
      for (;; ++r) {
        if (r == rows.size()) rows.emplace_back();
        bool free = true;
        for (const auto& iv : rows[r])
          if (lx0 < iv.second && iv.first < lx1) free = false;
        if (free) break;
      }
      rows[r].push_back({lx0, lx1});
      rows_of.push_back(static_cast<int>(r));
    }
    return rows_of;
  }

  /// An event label normally starts right of its line; near the right end of the box it
  /// ends left of it instead, so it stays above the box.
  bool event_label_flipped(double x_px, double width_px) const {
    const PixelRect& b = ax.layout_.box;
    return x_px + 4 + width_px > b.x + b.width + 2 && x_px - 4 - width_px >= b.x;
  }

  int event_rows() const {
    int n = 0;
    for (int r : event_label_rows()) n = std::max(n, r + 1);
    return n;
  }

  /// Lays the Axes out in `cell` with margins of at least `min` (so boxes of one grid column or
  /// row can be aligned); returns the margins used.
  Margins layout(const PixelRect& cell, const Margins& min = {}) {
    Axes::Layout L;
    L.cell = cell;
    const int th = text_size("0", tick_font()).height;
    const int lh = text_size("Ag", label_font()).height;
    const int tth = text_size("Ag", title_font()).height;
    const int top0 = pad() + (ax.title_.empty() ? 6 : tth + 14);
    int strip = 0;
    Margins m;
    m.bottom = std::max(min.bottom, pad() + tick_len() + 6 + th + (ax.xlabel_.empty() ? 0 : 10 + lh + 4) +
                                        below_legend_height(below_legend_width(cell.width)));
    m.right = std::max(min.right, pad() + static_cast<int>(std::lround(14 * fs())) + colorbar_extra());
    int ytick_w = text_size("0.0", tick_font()).width;
    PixelRect box;
    auto place = [&]() {
      m.left = std::max(min.left, pad() + (ax.ylabel_.empty() ? 0 : lh + 12) + ytick_w + 6 + tick_len());
      m.top = std::max(min.top, top0 + strip);
      box.x = cell.x + m.left;
      box.y = cell.y + m.top;
      box.width = std::max(20, cell.width - m.left - m.right);
      box.height = std::max(20, cell.height - m.top - m.bottom);
      ranges_for_box(box, L);
    };
    for (int iter = 0; iter < 3; ++iter) {
      place();
      ytick_w = max_label_width(L.yt, tick_font());
      L.box = box;
      ax.layout_ = L;
      strip = event_rows() * event_row_h();
    }
    if (m.top < top0 + strip) place();  // the label strip grew in the last pass
    L.box = box;
    L.valid = true;
    ax.layout_ = L;
    place_legend();
    return m;
  }

  // ------------------------------------------------------------------------------------------
  // Data to pixels.

  cv::Point2d px(double x, double y) const {
    const Axes::Layout& L = ax.layout_;
    return {L.box.x + (x - L.x.min) / L.x.span() * L.box.width,
            L.box.y + L.box.height - (y - L.y.min) / L.y.span() * L.box.height};
  }

  std::vector<cv::Point2d> pixels(const std::vector<double>& x, const std::vector<double>& y) const {
    std::vector<cv::Point2d> out(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (finite2(x[i], y[i])) {
        out[i] = px(x[i], y[i]);
      } else {
        out[i] = {std::nan(""), std::nan("")};
      }
    }
    return out;
  }

  Box clip_box() const {
    const PixelRect& b = ax.layout_.box;
    return {static_cast<double>(b.x), static_cast<double>(b.y), static_cast<double>(b.x + b.width),
            static_cast<double>(b.y + b.height)};
  }

  // ------------------------------------------------------------------------------------------
  // Legend.

  std::vector<const Item*> legend_items() const {
    std::vector<const Item*> v;
    for (const Item& it : ax.items_)
      if (!it.name.empty() && it.kind != Kind::kText && it.kind != Kind::kEvent) v.push_back(&it);
    return v;
  }

  int legend_row_h() const { return static_cast<int>(std::lround(24 * fs())); }
  int legend_sample_w() const { return static_cast<int>(std::lround(44 * fs())); }

  /// Where data is drawn inside the box: 4 on lines, markers and text, 1 on fills (spans do
  /// not count). The legend goes where the sum under it is smallest.
  cv::Mat occupancy() const {
    const PixelRect& b = ax.layout_.box;
    cv::Mat mask(b.height + 1, b.width + 1, CV_8UC1, cv::Scalar(0));
    const cv::Point2d o(b.x, b.y);
    const Box clip{-4.0, -4.0, b.width + 4.0, b.height + 4.0};
    const Color fill{1, 1, 1}, line{4, 4, 4};
    auto local = [&](std::vector<cv::Point2d> v) {
      for (auto& p : v) p -= o;
      return v;
    };
    for (const Item& it : ax.items_) {
      if (it.kind == Kind::kBand) {
        std::vector<cv::Point2d> poly;
        for (std::size_t k = 0; k < it.x.size(); ++k)
          if (finite2(it.x[k], it.y2[k])) poly.push_back(px(it.x[k], it.y2[k]) - o);
        for (std::size_t k = it.x.size(); k-- > 0;)
          if (finite2(it.x[k], it.y[k])) poly.push_back(px(it.x[k], it.y[k]) - o);
        if (poly.size() >= 3) fill_polygons(mask, {poly}, fill, 1.0);
      } else if (it.kind == Kind::kPolygon) {
        std::vector<cv::Point2d> poly;
        for (const auto& q : local(pixels(it.x, it.y)))
          if (finite2(q.x, q.y)) poly.push_back(q);
        if (poly.size() >= 3) fill_polygons(mask, {poly}, fill, 1.0);
      }
    }
    for (const Item& it : ax.items_) {
      SeriesStyle s = it.style;
      s.color = line;
      s.width_px = std::max(3.0, s.width_px + 2.0);
      if (it.kind == Kind::kLine) {
        const auto p = local(pixels(it.x, it.y));
        if (s.line == LineStyle::kNone) {
          for (const auto& q : p)
            if (finite2(q.x, q.y)) segment(mask, q, q, line, s.marker_size_px + 2.0);
        } else {
          s.line = LineStyle::kSolid;
          stroke(mask, p, s, clip);
        }
      } else if (it.kind == Kind::kHLine && std::isfinite(it.y[0])) {
        const double y = px(0, it.y[0]).y - o.y;
        s.line = LineStyle::kSolid;
        stroke(mask, {{0.0, y}, {static_cast<double>(b.width), y}}, s, clip);
      } else if (it.kind == Kind::kText && finite2(it.x[0], it.y[0])) {
        const cv::Point2d a = px(it.x[0], it.y[0]) - o;
        const cv::Point2d p = text_origin(it.name, a.x, a.y, it.halign, it.valign, legend_font());
        const cv::Size sz = text_size(it.name, legend_font());
        fill_polygons(mask, {{{p.x, p.y - sz.height}, {p.x + sz.width, p.y - sz.height}, {p.x + sz.width, p.y + 3},
                              {p.x, p.y + 3}}},
                      line, 1.0);
      }
    }
    return mask;
  }

  int legend_name_w() const {
    int name_w = 0;
    for (const Item* it : legend_items()) name_w = std::max(name_w, text_size(it->name, legend_font()).width);
    return name_w;
  }
  int legend_margin() const { return static_cast<int>(std::lround(8 * fs())); }
  /// Width of one legend column.
  int legend_col_w() const { return legend_sample_w() + legend_margin() + legend_name_w() + 2 * legend_margin(); }

  /// Width available to a kBelow legend in a cell `cell_width_px` wide (a conservative estimate
  /// of the box width, known before the layout so the reserved height matches the legend).
  int below_legend_width(int cell_width_px) const {
    return std::max(1, cell_width_px - static_cast<int>(std::lround(220 * fs())) - colorbar_extra());
  }

  /// Columns of a kBelow legend that fit `width_px` (at least 1, at most the entry count).
  int below_legend_cols(int width_px) const {
    const int n = static_cast<int>(legend_items().size());
    const int m = legend_margin();
    int cols = 1;
    while (cols < n && m + (cols + 1) * legend_col_w() <= width_px) ++cols;
    return cols;
  }

  /// Height reserved under the x label for a kBelow legend (0 for other placements).
  int below_legend_height(int width_px) const {
    const int n = static_cast<int>(legend_items().size());
    if (ax.legend_ != LegendLocation::kBelow || n == 0) return 0;
    const int cols = below_legend_cols(width_px);
    const int rows = (n + cols - 1) / cols;
    return legend_margin() + rows * legend_row_h() + legend_margin() + static_cast<int>(std::lround(6 * fs()));
  }

  void place_legend() {
    Axes::Layout& L = ax.layout_;
    L.legend = {};
    L.legend_cols = 1;
    const auto items = legend_items();
    if (items.empty() || ax.legend_ == LegendLocation::kNone) return;
    if (ax.legend_ == LegendLocation::kBelow) {
      const int n = static_cast<int>(items.size());
      const int m = legend_margin();
      const int cols = below_legend_cols(below_legend_width(L.cell.width));
      const int rows = (n + cols - 1) / cols;
      const int w = m + cols * legend_col_w() - m;
      const int h = m / 2 + rows * legend_row_h() + m / 2;
      const int th = text_size("0", tick_font()).height;
      const int lh = text_size("Ag", label_font()).height;
      L.legend = {L.box.x + (L.box.width - w) / 2,
                  L.box.y + L.box.height + tick_len() + 6 + th + (ax.xlabel_.empty() ? 0 : 10 + lh + 4) + m, w, h};
      L.legend_cols = cols;
      return;
    }
    const int n = static_cast<int>(items.size());
    const int m = legend_margin();
    const PixelRect& b = L.box;
    const int inset = static_cast<int>(std::lround(8 * fs()));
    auto size_for = [&](int cols) {
      const int rows = (n + cols - 1) / cols;
      return cv::Size(m + cols * legend_col_w() - m, m / 2 + rows * legend_row_h() + m / 2);
    };
    auto at = [&](LegendLocation where, int cols) {
      const cv::Size sz = size_for(cols);
      PixelRect r{0, 0, sz.width, sz.height};
      const bool right = where == LegendLocation::kUpperRight || where == LegendLocation::kLowerRight;
      const bool upper = where == LegendLocation::kUpperRight || where == LegendLocation::kUpperLeft;
      r.x = right ? b.x + b.width - inset - sz.width : b.x + inset;
      r.y = upper ? b.y + inset : b.y + b.height - inset - sz.height;
      return r;
    };
    if (ax.legend_ != LegendLocation::kAuto) {
      L.legend = at(ax.legend_, 1);
      return;
    }
    const LegendLocation order[4] = {LegendLocation::kUpperRight, LegendLocation::kUpperLeft,
                                     LegendLocation::kLowerRight, LegendLocation::kLowerLeft};
    cv::Mat occ = occupancy();
    auto score = [&](const PixelRect& r) {
      const int g = 4;
      const cv::Rect rr = cv::Rect(r.x - b.x - g, r.y - b.y - g, r.width + 2 * g, r.height + 2 * g) &
                          cv::Rect(0, 0, occ.cols, occ.rows);
      return rr.empty() ? 0.0 : cv::sum(occ(rr))[0];
    };
    // Widest column count that fits the box: with equal aspect, head room is expensive (both
    // ranges grow), so a flatter legend is tried first.
    int max_cols = 1;
    while (max_cols < std::min(n, 4) && size_for(max_cols + 1).width + 2 * inset <= b.width) ++max_cols;
    auto best_of = [&](std::size_t corners, int cols) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < corners; ++i) {
        const double sc = score(at(order[i], cols));
        if (sc < best) {
          best = sc;
          L.legend = at(order[i], cols);
          L.legend_cols = cols;
        }
      }
      return best;
    };
    double best = best_of(4, 1);
    for (int cols = 2; cols <= max_cols && best > 0.0; ++cols) best = best_of(4, cols);
    // Every corner covers data: make head room above the data (automatic y only) so an upper
    // corner is free, then re-tick. With equal aspect the x range widens to match. The legend
    // keeps one column if that costs at most a quarter of the box height (a sixth with equal
    // aspect, where head room shrinks both axes), else it goes as flat as fits.
    int cols = 1;
    const double budget = ax.equal_aspect_ ? b.height / 6.0 : b.height / 4.0;
    while (cols < max_cols && size_for(cols).height + 2 * inset > budget) ++cols;
    const int h = size_for(cols).height;
    const int ty = std::clamp(static_cast<int>(b.height / (60.0 * fs())), 2, 10);
    const int tx = std::clamp(static_cast<int>(b.width / (100.0 * fs())), 2, 10);
    if (best > 0.0 && !ax.ylim_ && h + 2 * inset < b.height / 2) {
      const double frac = static_cast<double>(b.height) / (b.height - h - 2 * inset);
      L.y.max = L.y.min + L.y.span() * frac;
      if (ax.equal_aspect_) {
        equalise(L.x, L.y, b);
        L.xt = x_ticks_for(L.x, tx);
      }
      L.yt = y_ticks_of(L.y, ty);
      occ = occupancy();
      best_of(2, cols);
    }
  }

  // ------------------------------------------------------------------------------------------
  // Drawing.

  void draw(cv::Mat& img) {
    const Axes::Layout& L = ax.layout_;
    const PixelRect& b = L.box;
    const Box clip = clip_box();
    // The plotting box as an OpenCV region: shapes drawn into `roi` cannot leave it.
    cv::Mat roi = img(cv::Rect(b.x, b.y, b.width + 1, b.height + 1));
    const cv::Point2d o(b.x, b.y);
    auto local = [&](std::vector<cv::Point2d> v) {
      for (auto& p : v) p -= o;
      return v;
    };
    const Box lclip{clip.x0 - o.x - 4, clip.y0 - o.y - 4, clip.x1 - o.x + 4, clip.y1 - o.y + 4};

    // Spans.
    for (const Item& it : ax.items_) {
      if (it.kind != Kind::kSpan || !finite2(it.x[0], it.x[1])) continue;
      const double x0 = px(it.x[0], 0).x - o.x, x1 = px(it.x[1], 0).x - o.x;
      fill_polygons(roi, {{{x0, -2.0}, {x1, -2.0}, {x1, b.height + 2.0}, {x0, b.height + 2.0}}}, it.color, it.alpha);
    }
    // Grid.
    if (ax.grid_) {
      const Color grid{222, 222, 222};
      for (double v : L.xt.values) {
        const double x = px(v, 0).x - o.x;
        segment(roi, {x, 0.0}, {x, static_cast<double>(b.height)}, grid, 1);
      }
      for (double v : L.yt.values) {
        const double y = px(0, v).y - o.y;
        segment(roi, {0.0, y}, {static_cast<double>(b.width), y}, grid, 1);
      }
    }
    // Fills.
    for (const Item& it : ax.items_) {
      if (it.kind == Kind::kBand) {
        std::vector<std::vector<cv::Point2d>> polys;
        std::size_t i = 0;
        while (i < it.x.size()) {
          while (i < it.x.size() && !(finite2(it.x[i], it.y[i]) && std::isfinite(it.y2[i]))) ++i;
          std::size_t j = i;
          while (j < it.x.size() && finite2(it.x[j], it.y[j]) && std::isfinite(it.y2[j])) ++j;
          if (j - i >= 2) {
            std::vector<cv::Point2d> poly;
            for (std::size_t k = i; k < j; ++k) poly.push_back(px(it.x[k], it.y2[k]) - o);
            for (std::size_t k = j; k-- > i;) poly.push_back(px(it.x[k], it.y[k]) - o);
            polys.push_back(std::move(poly));
          }
          i = j;
        }
        fill_polygons(roi, polys, it.color, it.alpha);
      } else if (it.kind == Kind::kPolygon) {
        const auto p = local(pixels(it.x, it.y));
        std::vector<cv::Point2d> poly;
        for (const auto& q : p)
          if (finite2(q.x, q.y)) poly.push_back(q);
        if (poly.size() < 3) continue;
        fill_polygons(roi, {poly}, it.color, it.alpha);
        if (it.edge) {
          poly.push_back(poly.front());
          SeriesStyle s;
          s.color = *it.edge;
          s.width_px = 1.0;
          stroke(roi, poly, s, lclip);
        }
      }
    }
    // Lines.
    for (const Item& it : ax.items_) {
      if (it.kind == Kind::kHLine) {
        if (!std::isfinite(it.y[0])) continue;
        const double y = px(0, it.y[0]).y - o.y;
        stroke(roi, {{0.0, y}, {static_cast<double>(b.width), y}}, it.style, lclip);
      } else if (it.kind == Kind::kLine) {
        const auto p = local(pixels(it.x, it.y));
        stroke(roi, p, it.style, lclip);
        markers(roi, p, it.style, {-0.5, -0.5, b.width + 0.5, b.height + 0.5});
      }
    }
    // Events: lines inside the box, labels in the strip above it (rows from event_label_rows).
    {
      const Font f = small_font();
      const std::vector<int> rows = event_label_rows();
      std::size_t k = 0;
      for (const Item& it : ax.items_) {
        if (it.kind != Kind::kEvent) continue;
        const int row = rows[k++];
        if (!std::isfinite(it.x[0])) continue;
        const double x = px(it.x[0], 0).x - o.x;
        SeriesStyle s;
        s.color = it.color;
        s.line = it.style.line;
        s.width_px = 1.5;
        stroke(roi, {{x, 0.0}, {x, static_cast<double>(b.height)}}, s, lclip);
        if (row < 0) continue;
        const double ax_x = x + o.x;
        const double base = b.y - 4 * fs() - row * event_row_h();
        segment(img, {ax_x, base + 2}, {ax_x, static_cast<double>(b.y)}, it.color, 1);
        if (event_label_flipped(ax_x, text_size(it.name, f).width)) {
          put_text(img, it.name, ax_x - 4, base, HAlign::kRight, VAlign::kBaseline, f, it.color);
        } else {
          put_text(img, it.name, ax_x + 4, base, HAlign::kLeft, VAlign::kBaseline, f, it.color);
        }
      }
    }
    // Text annotations.
    for (const Item& it : ax.items_) {
      if (it.kind != Kind::kText || !finite2(it.x[0], it.y[0])) continue;
      const cv::Point2d p = px(it.x[0], it.y[0]) - o;
      if (std::abs(p.x) > 1e6 || std::abs(p.y) > 1e6) continue;  // far outside: nothing visible
      put_text(roi, it.name, p.x, p.y, it.halign, it.valign, legend_font(), it.color);
    }

    draw_frame_and_labels(img);
    draw_colorbar(img);
    draw_legend(img);
  }

  void draw_frame_and_labels(cv::Mat& img) {
    const Axes::Layout& L = ax.layout_;
    const PixelRect& b = L.box;
    const Color ink{40, 40, 40};
    cv::rectangle(img, cv::Point(b.x, b.y), cv::Point(b.x + b.width, b.y + b.height), bgr(ink), 1, cv::LINE_8);
    const Font tf = tick_font();
    const int tl = tick_len();
    for (std::size_t i = 0; i < L.xt.values.size(); ++i) {
      const double x = px(L.xt.values[i], 0).x;
      segment(img, {x, b.y + b.height + 0.0}, {x, b.y + b.height + static_cast<double>(tl)}, ink, 1);
      put_text(img, L.xt.labels[i], x, b.y + b.height + tl + 6, HAlign::kCenter, VAlign::kTop, tf, ink);
    }
    int ytick_w = 0;
    for (std::size_t i = 0; i < L.yt.values.size(); ++i) {
      const double y = px(0, L.yt.values[i]).y;
      segment(img, {b.x + 0.0, y}, {b.x - static_cast<double>(tl), y}, ink, 1);
      put_text(img, L.yt.labels[i], b.x - tl - 5, y, HAlign::kRight, VAlign::kCenter, tf, ink);
      ytick_w = std::max(ytick_w, text_size(L.yt.labels[i], tf).width);
    }
    const Font lf = label_font();
    const int th = text_size("0", tf).height;
    if (!ax.xlabel_.empty())
      put_text(img, ax.xlabel_, b.x + 0.5 * b.width, b.y + b.height + tl + 6 + th + 10, HAlign::kCenter, VAlign::kTop,
               lf, ink);
    if (!ax.ylabel_.empty()) {
      const int lh = text_size("Ag", lf).height;
      put_text_vertical(img, ax.ylabel_, b.x - tl - 5 - ytick_w - 10 - 0.5 * lh, b.y + 0.5 * b.height, lf, ink);
    }
    if (!ax.title_.empty())
      put_text(img, ax.title_, b.x + 0.5 * b.width, b.y - 10 - event_rows() * event_row_h(), HAlign::kCenter,
               VAlign::kBaseline, title_font(), ink);
  }

  void draw_colorbar(cv::Mat& img) {
    if (!ax.colorbar_) return;
    const ColorScale& cs = *ax.colorbar_;
    const PixelRect& b = ax.layout_.box;
    ColorbarLook{fs()}.draw(
        img, b.x + b.width + cbar_gap(), b.y, b.height, [&](double t) { return colormap_color(cs.map, t); },
        {cs.min, cs.max}, ax.colorbar_label_);
  }

  void draw_legend(cv::Mat& img) {
    const PixelRect& r = ax.layout_.legend;
    if (r.width == 0) return;
    fill_polygons(img, {{{r.x + 0.0, r.y + 0.0}, {r.x + r.width + 0.0, r.y + 0.0},
                         {r.x + r.width + 0.0, r.y + r.height + 0.0}, {r.x + 0.0, r.y + r.height + 0.0}}},
                  opt.background, 0.88);
    cv::rectangle(img, cv::Point(r.x, r.y), cv::Point(r.x + r.width, r.y + r.height), bgr({150, 150, 150}), 1,
                  cv::LINE_8);
    const int m = static_cast<int>(std::lround(8 * fs()));
    const int rh = legend_row_h();
    const int sw = legend_sample_w();
    const Box clip{static_cast<double>(r.x), static_cast<double>(r.y), static_cast<double>(r.x + r.width),
                   static_cast<double>(r.y + r.height)};
    const int cols = std::max(1, ax.layout_.legend_cols);
    const int cw = legend_col_w();
    int k = 0;
    for (const Item* it : legend_items()) {
      const int row = k / cols, col = k % cols;
      const double cy = r.y + m / 2 + (row + 0.5) * rh;
      const double sx0 = r.x + m + col * cw, sx1 = sx0 + sw;
      switch (it->kind) {
        case Kind::kLine:
        case Kind::kHLine: {
          SeriesStyle s = it->style;
          stroke(img, {{sx0, cy}, {sx1, cy}}, s, clip);
          if (s.marker != Marker::kNone) marker(img, {0.5 * (sx0 + sx1), cy}, s);
          break;
        }
        default: {
          const double hh = 0.3 * rh;
          // Faint spans and bands get a slightly stronger swatch; outline-only shapes none.
          const double a = it->alpha <= 0.0 ? 0.0 : std::max(it->alpha, 0.25);
          fill_polygons(img, {{{sx0, cy - hh}, {sx1, cy - hh}, {sx1, cy + hh}, {sx0, cy + hh}}}, it->color, a);
          if (it->edge) {
            cv::rectangle(img, fixed(sx0, cy - hh), fixed(sx1, cy + hh), bgr(*it->edge), 1, cv::LINE_AA, kShift);
          }
          break;
        }
      }
      put_text(img, it->name, sx1 + m, cy, HAlign::kLeft, VAlign::kCenter, legend_font(), {20, 20, 20});
      ++k;
    }
  }
};

// -----------------------------------------------------------------------------------------------
// Axes.

void Axes::set_title(const std::string& title) { title_ = title; }
void Axes::set_xlabel(const std::string& label, const std::string& unit) { xlabel_ = with_unit(label, unit); }
void Axes::set_ylabel(const std::string& label, const std::string& unit) { ylabel_ = with_unit(label, unit); }

void Axes::set_xlim(double min, double max) {
  if (!(std::isfinite(min) && std::isfinite(max) && min < max)) {
    std::ostringstream os;
    os << "plot: set_xlim(" << min << ", " << max << ") needs finite min < max";
    throw InputError(os.str());
  }
  xlim_ = Range{min, max};
}

void Axes::set_ylim(double min, double max) {
  if (!(std::isfinite(min) && std::isfinite(max) && min < max)) {
    std::ostringstream os;
    os << "plot: set_ylim(" << min << ", " << max << ") needs finite min < max";
    throw InputError(os.str());
  }
  ylim_ = Range{min, max};
}

void Axes::set_equal_aspect(bool equal) { equal_aspect_ = equal; }
void Axes::set_grid(bool on) { grid_ = on; }
void Axes::set_legend(LegendLocation where) { legend_ = where; }

SeriesStyle Axes::next_style() { return default_style(next_style_++); }

void Axes::plot(const std::vector<double>& x, const std::vector<double>& y, const std::string& name,
                const std::optional<SeriesStyle>& style) {
  require_same_size(("plot '" + name + "' x and y").c_str(), x.size(), y.size());
  Item it;
  it.kind = Item::Kind::kLine;
  it.name = name;
  it.x = x;
  it.y = y;
  it.style = style ? *style : next_style();
  it.style.validate();
  it.color = it.style.color;
  items_.push_back(std::move(it));
}

void Axes::scatter(const std::vector<double>& x, const std::vector<double>& y, const std::string& name,
                   const std::optional<SeriesStyle>& style) {
  SeriesStyle s = style ? *style : next_style();
  s.line = LineStyle::kNone;
  if (s.marker == Marker::kNone) s.marker = Marker::kCircle;
  plot(x, y, name, s);
}

void Axes::hline(double y, const std::string& name, const SeriesStyle& style) {
  style.validate();
  Item it;
  it.kind = Item::Kind::kHLine;
  it.name = name;
  it.y = {y};
  it.style = style;
  it.color = style.color;
  items_.push_back(std::move(it));
}

void Axes::band(const std::vector<double>& x, const std::vector<double>& y_low, const std::vector<double>& y_high,
                const std::string& name, const Color& color, double alpha) {
  require_same_size(("band '" + name + "' x and y_low").c_str(), x.size(), y_low.size());
  require_same_size(("band '" + name + "' x and y_high").c_str(), x.size(), y_high.size());
  require_alpha("band alpha", alpha);
  Item it;
  it.kind = Item::Kind::kBand;
  it.name = name;
  it.x = x;
  it.y = y_low;
  it.y2 = y_high;
  it.color = color;
  it.alpha = alpha;
  items_.push_back(std::move(it));
}

void Axes::vspan(double x0, double x1, const std::string& name, const Color& color, double alpha) {
  require_alpha("vspan alpha", alpha);
  Item it;
  it.kind = Item::Kind::kSpan;
  it.name = name;
  it.x = {std::min(x0, x1), std::max(x0, x1)};
  it.color = color;
  it.alpha = alpha;
  items_.push_back(std::move(it));
}

void Axes::event(double x, const std::string& label, const Color& color, LineStyle line) {
  Item it;
  it.kind = Item::Kind::kEvent;
  it.name = label;
  it.x = {x};
  it.color = color;
  it.style.line = line;
  items_.push_back(std::move(it));
}

void Axes::polygon(const std::vector<double>& x, const std::vector<double>& y, const std::string& name,
                   const Color& fill, double alpha, const std::optional<Color>& edge) {
  require_same_size(("polygon '" + name + "' x and y").c_str(), x.size(), y.size());
  require_alpha("polygon alpha", alpha);
  Item it;
  it.kind = Item::Kind::kPolygon;
  it.name = name;
  it.x = x;
  it.y = y;
  it.color = fill;
  it.alpha = alpha;
  it.edge = edge;
  items_.push_back(std::move(it));
}

void Axes::rectangle(double x0, double y0, double x1, double y1, const std::string& name, const Color& fill,
                     double alpha, const std::optional<Color>& edge) {
  polygon({x0, x1, x1, x0}, {y0, y0, y1, y1}, name, fill, alpha, edge);
}

void Axes::text(double x, double y, const std::string& text, const Color& color, HAlign halign,
                VAlign valign) {
  Item it;
  it.kind = Item::Kind::kText;
  it.name = text;
  it.x = {x};
  it.y = {y};
  it.color = color;
  it.halign = halign;
  it.valign = valign;
  items_.push_back(std::move(it));
}

namespace {
Ticks checked_ticks(const char* what, const std::vector<double>& values,
                    const std::vector<std::string>& labels) {
  require_same_size((std::string(what) + " values and labels").c_str(), values.size(), labels.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]) || (i > 0 && !(values[i] > values[i - 1]))) {
      std::ostringstream os;
      os << "plot: " << what << ": value " << i << " = " << values[i]
         << " must be finite and greater than the one before";
      throw InputError(os.str());
    }
  }
  Ticks t;
  t.values = values;
  t.labels = labels;
  return t;
}
}  // namespace

void Axes::set_xticks(const std::vector<double>& values, const std::vector<std::string>& labels) {
  xticks_ = checked_ticks("set_xticks", values, labels);
}

void Axes::set_yticks(const std::vector<double>& values, const std::vector<std::string>& labels) {
  yticks_ = checked_ticks("set_yticks", values, labels);
}

void Axes::colorbar(const ColorScale& scale, const std::string& label, const std::string& unit) {
  scale.validate();
  colorbar_ = scale;
  colorbar_label_ = with_unit(label, unit);
}

void Axes::require_layout() const {
  if (!layout_.valid) throw std::logic_error("plot: Axes queried before Figure::layout()");
}

PixelPoint Axes::to_pixel(double x, double y) const {
  require_layout();
  const Layout& L = layout_;
  return {L.box.x + (x - L.x.min) / L.x.span() * L.box.width,
          L.box.y + L.box.height - (y - L.y.min) / L.y.span() * L.box.height};
}

PixelRect Axes::box() const {
  require_layout();
  return layout_.box;
}
Range Axes::x_range() const {
  require_layout();
  return layout_.x;
}
Range Axes::y_range() const {
  require_layout();
  return layout_.y;
}
const Ticks& Axes::x_ticks() const {
  require_layout();
  return layout_.xt;
}
const Ticks& Axes::y_ticks() const {
  require_layout();
  return layout_.yt;
}
PixelRect Axes::legend_box() const {
  require_layout();
  return layout_.legend;
}

// -----------------------------------------------------------------------------------------------
// Figure.

void FigureOptions::validate() const {
  require_range("FigureOptions.width_px", width_px, 320, 10000);
  require_range("FigureOptions.height_px", height_px, 240, 10000);
  require_range("FigureOptions.font_scale", font_scale, 0.5, 4.0);
  require_range("FigureOptions.png_compression", png_compression, 0, 9);
}

Figure::Figure(int rows, int cols, const FigureOptions& options) : rows_(rows), cols_(cols), options_(options) {
  require_range("Figure rows", rows, 1, 8);
  require_range("Figure cols", cols, 1, 8);
  options_.validate();
  axes_.resize(static_cast<std::size_t>(rows * cols));
}

void Figure::set_row_heights(const std::vector<double>& weights) {
  if (weights.size() != static_cast<std::size_t>(rows_)) {
    throw InputError("plot: set_row_heights: " + std::to_string(weights.size()) + " weights for " +
                     std::to_string(rows_) + " rows");
  }
  for (double w : weights) {
    if (!(std::isfinite(w) && w > 0.0)) throw InputError("plot: set_row_heights: weight " + std::to_string(w) + " is not positive");
  }
  row_heights_ = weights;
}

Axes& Figure::axes(int r, int c) {
  if (r < 0 || r >= rows_ || c < 0 || c >= cols_) {
    std::ostringstream os;
    os << "plot: axes(" << r << ", " << c << ") outside a " << rows_ << " x " << cols_ << " figure";
    throw std::out_of_range(os.str());
  }
  return axes_[static_cast<std::size_t>(r * cols_ + c)];
}

void Figure::set_title(const std::string& title) { title_ = title; }

void Figure::set_colorbar(const ColorRamp& ramp, const std::string& label, const std::string& unit) {
  ramp.validate();
  colorbar_ = ramp;
  colorbar_label_ = with_unit(label, unit);
}

Color ColorRamp::at(double value) const {
  if (std::isnan(value) || colors.empty()) return {128, 128, 128};
  if (colors.size() == 1) return colors.front();
  const double t = std::min(std::max((value - min) / (max - min), 0.0), 1.0);
  const double x = t * static_cast<double>(colors.size() - 1);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(x), colors.size() - 2);
  const double f = x - static_cast<double>(k);
  const Color& a = colors[k];
  const Color& b = colors[k + 1];
  auto ch = [f](std::uint8_t u, std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(u + f * (v - u)));
  };
  return {ch(a.r, b.r), ch(a.g, b.g), ch(a.b, b.b)};
}

void ColorRamp::validate() const {
  if (!(std::isfinite(min) && std::isfinite(max) && min < max) || colors.size() < 2) {
    std::ostringstream os;
    os << "plot: ColorRamp min = " << min << ", max = " << max << " with " << colors.size()
       << " colours: needs finite min < max and at least 2 colours";
    throw InputError(os.str());
  }
}

namespace {
int figure_title_height(const FigureOptions& o, const std::string& title) {
  if (title.empty()) return 0;
  int baseline = 0;
  const cv::Size sz = cv::getTextSize(title, cv::FONT_HERSHEY_SIMPLEX, 0.85 * o.font_scale, 2, &baseline);
  return sz.height + static_cast<int>(std::lround(22 * o.font_scale));
}
}  // namespace

void Figure::layout() {
  const int top = figure_title_height(options_, title_);
  // A shared colour bar takes a strip at the right edge; the grid gets the rest.
  const ColorbarLook look{options_.font_scale};
  int bar_strip = 0;
  if (colorbar_) {
    bar_strip = look.bar_width() + look.annotation_width({colorbar_->min, colorbar_->max}, colorbar_label_) +
                static_cast<int>(std::lround(12 * options_.font_scale));
  }
  const int W = options_.width_px - bar_strip;
  const int H = options_.height_px - top;
  // Row r spans [row_y(r), row_y(r + 1)): equal rows, or cumulative weights.
  double weight_sum = 0.0;
  for (double w : row_heights_) weight_sum += w;
  auto row_y = [&](int r) {
    if (row_heights_.empty()) return top + r * H / rows_;
    double acc = 0.0;
    for (int i = 0; i < r; ++i) acc += row_heights_[static_cast<std::size_t>(i)];
    return top + static_cast<int>(std::lround(H * acc / weight_sum));
  };
  auto cell_of = [&](int r, int c) {
    PixelRect cell;
    cell.x = c * W / cols_;
    cell.y = row_y(r);
    cell.width = (c + 1) * W / cols_ - cell.x;
    cell.height = row_y(r + 1) - cell.y;
    return cell;
  };
  // Pass 1: each Axes on its own. Pass 2: the widest margins of each grid column (left, right)
  // and row (top, bottom), so boxes line up and a time maps to one column in stacked plots.
  std::vector<Margins> col_max(static_cast<std::size_t>(cols_)), row_max(static_cast<std::size_t>(rows_));
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const Margins m = AxesRenderer{options_, axes(r, c)}.layout(cell_of(r, c));
      auto& cm = col_max[static_cast<std::size_t>(c)];
      auto& rm = row_max[static_cast<std::size_t>(r)];
      cm.left = std::max(cm.left, m.left);
      cm.right = std::max(cm.right, m.right);
      rm.top = std::max(rm.top, m.top);
      rm.bottom = std::max(rm.bottom, m.bottom);
    }
  }
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      Margins min;
      min.left = col_max[static_cast<std::size_t>(c)].left;
      min.right = col_max[static_cast<std::size_t>(c)].right;
      min.top = row_max[static_cast<std::size_t>(r)].top;
      min.bottom = row_max[static_cast<std::size_t>(r)].bottom;
      AxesRenderer{options_, axes(r, c)}.layout(cell_of(r, c), min);
    }
  }
  colorbar_box_ = {};
  if (colorbar_) {
    int y0 = options_.height_px, y1 = 0;
    for (const Axes& a : axes_) {
      y0 = std::min(y0, a.layout_.box.y);
      y1 = std::max(y1, a.layout_.box.y + a.layout_.box.height);
    }
    colorbar_box_ = {W, y0, look.bar_width(), std::max(1, y1 - y0)};
  }
}

Image Figure::render() {
  layout();
  cv::Mat img(options_.height_px, options_.width_px, CV_8UC3, bgr(options_.background));
  if (!title_.empty()) {
    const Font f{0.85 * options_.font_scale, 2};
    put_text(img, title_, 0.5 * options_.width_px, 12 * options_.font_scale, HAlign::kCenter, VAlign::kTop, f,
             {20, 20, 20});
  }
  for (Axes& a : axes_) AxesRenderer{options_, a}.draw(img);
  if (colorbar_) {
    const ColorRamp& ramp = *colorbar_;
    ColorbarLook{options_.font_scale}.draw(
        img, colorbar_box_.x, colorbar_box_.y, colorbar_box_.height,
        [&](double t) { return ramp.at(ramp.min + t * (ramp.max - ramp.min)); }, {ramp.min, ramp.max},
        colorbar_label_);
  }
  cv::Mat rgb;
  cv::cvtColor(img, rgb, cv::COLOR_BGR2RGB);
  Image out;
  out.width = rgb.cols;
  out.height = rgb.rows;
  out.rgb.assign(rgb.data, rgb.data + rgb.total() * rgb.elemSize());
  return out;
}

std::vector<std::uint8_t> encode_png(const Image& im, int compression) {
  require_range("png compression", compression, 0, 9);
  if (im.width <= 0 || im.height <= 0 ||
      im.rgb.size() != static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height) * 3) {
    throw InputError("plot: encode_png: the image is empty or its size does not match its pixels");
  }
  cv::Mat rgb(im.height, im.width, CV_8UC3, const_cast<std::uint8_t*>(im.rgb.data()));
  cv::Mat bgr_img;
  cv::cvtColor(rgb, bgr_img, cv::COLOR_RGB2BGR);
  std::vector<std::uint8_t> buf;
  const std::vector<int> params{cv::IMWRITE_PNG_COMPRESSION, compression, cv::IMWRITE_PNG_STRATEGY,
                                cv::IMWRITE_PNG_STRATEGY_DEFAULT};
  if (!cv::imencode(".png", bgr_img, buf, params)) throw std::runtime_error("plot: PNG encoding failed");
  return buf;
}

Image stack_images(const std::vector<Image>& images, const Color& background) {
  Image out;
  for (const Image& im : images) {
    out.width = std::max(out.width, im.width);
    out.height += im.height;
  }
  out.rgb.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3);
  for (std::size_t i = 0; i < out.rgb.size(); i += 3) {
    out.rgb[i] = background.r;
    out.rgb[i + 1] = background.g;
    out.rgb[i + 2] = background.b;
  }
  std::size_t row0 = 0;
  for (const Image& im : images) {
    for (int r = 0; r < im.height; ++r) {
      const auto src = im.rgb.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(r) * im.width * 3);
      std::copy(src, src + static_cast<std::ptrdiff_t>(im.width) * 3,
                out.rgb.begin() + static_cast<std::ptrdiff_t>((row0 + static_cast<std::size_t>(r)) * out.width * 3));
    }
    row0 += static_cast<std::size_t>(im.height);
  }
  return out;
}

void write_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw InputError("plot: cannot open '" + path + "' for writing");
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  f.close();
  if (!f) throw InputError("plot: writing '" + path + "' failed");
}

std::vector<std::uint8_t> Figure::encode_png() { return plot::encode_png(render(), options_.png_compression); }

void Figure::save_png(const std::string& path) { write_file(path, encode_png()); }

}  // namespace biped::plot
