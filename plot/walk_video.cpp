#include "plot/walk_video.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <ostream>
#include <tuple>

#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "plot/walk_scene.h"
#include "base/input_error.h"
#include "robot/urdf_loader.h"

namespace biped::plot {

namespace {

using namespace scene;  // NOLINT(google-build-using-namespace): the shared drawing pieces

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kGroundBand_m = 0.2;  // side view below z = 0: where event labels go

// Colours of the video's own items (the quantities keep the figures' colours).
constexpr Color kSwing{204, 121, 167};     // reddish purple: swing foot path
constexpr Color kTarget{120, 0, 140};      // purple: planned landing (as in the figures)
constexpr Color kRobotTop{90, 100, 130};   // robot seen from above
constexpr Color kFootprint{213, 94, 0};    // actual footprints (as in footprints.png)

void require_range(const char* name, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi)) {
    throw InputError(std::string("plot: video ") + name + " = " + fmt(v, 3) + " is outside [" + fmt(lo, 2) + ", " +
                     fmt(hi, 2) + "]");
  }
}

/// Values of column `index` of `field` in rows [i0, i1] (NaN where `valid` is 0).
void slice(const ChannelData& c, const std::string& field, std::size_t index, std::size_t i0, std::size_t i1,
           std::vector<double>& out) {
  out.clear();
  const FieldColumn& f = c.field(field);
  for (std::size_t i = i0; i <= i1 && i < c.size(); ++i) out.push_back(f.values[i * f.width + index]);
}

/// Rows [i0, i1] of `c` covering the time interval [t0, t1].
std::pair<std::size_t, std::size_t> rows_between(const ChannelData& c, double t0, double t1) {
  const auto a = std::lower_bound(c.t_s.begin(), c.t_s.end(), t0 - 1e-9);
  auto b = std::upper_bound(c.t_s.begin(), c.t_s.end(), t1 + 1e-9);
  const std::size_t i0 = static_cast<std::size_t>(a - c.t_s.begin());
  std::size_t i1 = static_cast<std::size_t>(b - c.t_s.begin());
  i1 = i1 == 0 ? 0 : i1 - 1;
  return {std::min(i0, i1), i1};
}

}  // namespace

void VideoOptions::validate() const {
  require_range("speed", speed, 0.01, 100.0);
  require_range("fps", fps, 1.0, 240.0);
  if (width_px < 640 || width_px > 3840 || width_px % 2 != 0) {
    throw InputError("plot: video width_px = " + std::to_string(width_px) + ": expected an even number in [640, 3840]");
  }
  if (height_px < 360 || height_px > 2160 || height_px % 2 != 0) {
    throw InputError("plot: video height_px = " + std::to_string(height_px) + ": expected an even number in [360, 2160]");
  }
  bool ok = codec.size() == 4;
  for (char c : codec) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == ' ');
  if (!ok) {
    throw InputError("plot: video codec '" + codec + "': expected a FourCC of four characters [A-Za-z0-9 ], e.g. mp4v");
  }
  require_range("event_hold_s", event_hold_s, 0.0, 10.0);
  require_range("trail_s", trail_s, 0.0, 60.0);
}

int video_frame_count(double t0_s, double t1_s, const VideoOptions& options) {
  const double span = std::max(0.0, t1_s - t0_s);
  return static_cast<int>(std::floor(span * options.fps / options.speed + 1e-9)) + 1;
}

// ---------------------------------------------------------------------------------------------

struct WalkVideo::Impl {
  const WalkLog& log;
  VideoOptions opt;
  RobotModel model;
  RobotShape shape;
  const ChannelData* truth = nullptr;
  const ChannelData* tel = nullptr;
  std::optional<LinkPoses> poses;
  std::vector<LoggedEvent> events;
  std::optional<app::Terrain> terrain;
  std::string terrain_why;
  double hl = 0.1, hw = 0.06;  // sole half sizes, m
  // Camera: data limits of both views (fixed over the walk).
  double x0 = 0, x1 = 1, z0 = 0, z1 = 1, y0 = -1, y1 = 1;
  std::vector<double> silhouette_x, silhouette_z;
  PixelRect side_box, top_box;

  Impl(const WalkLog& l, const VideoOptions& o) : log(l), opt(o) {}

  std::vector<Eigen::Isometry3d> links_at(std::size_t row) const { return poses->at(truth->t_s[row]); }

  Figure build(double t, bool for_layout) const;
};

WalkVideo::WalkVideo(const WalkLog& log, const VideoOptions& options) : impl_(std::make_unique<Impl>(log, options)) {
  options.validate();
  Impl& m = *impl_;
  // What the video needs, named when missing.
  m.truth = &log.channel("/truth");
  for (const char* f : {"waist_position_m", "right_sole_pose", "left_sole_pose"}) m.truth->field(f);
  m.tel = &log.channel("/controller");
  for (const char* f : {"measured_cog_m", "ref_cog_m", "measured_zmp_m", "ref_zmp_m", "swing_foot"}) m.tel->field(f);
  m.events = log.events();
  if (!log.urdf_xml) throw MissingData("attachment robot.urdf");
  m.model = parse_urdf(*log.urdf_xml, log.path + " (robot.urdf attachment)");
  m.shape = robot_shape(m.model);
  m.poses.emplace(log, m.model);
  m.terrain = terrain_of(log, &m.terrain_why);
  std::tie(m.hl, m.hw) = sole_half_size(log);

  // Extent of the walk: robot (sampled every 0.25 s), soles, COG.
  const ChannelData& tr = *m.truth;
  double xa = std::numeric_limits<double>::infinity(), xb = -xa, za = 0.0, ya = xa, yb = -xa;
  for (double ts = tr.t_s.front();; ts += 0.25) {
    const std::size_t row = tr.nearest(std::min(ts, tr.t_s.back()));
    for (const ShapeView& v : robot_views(m.shape, m.links_at(row), View::kSide)) {
      for (double x : v.x) xa = std::min(xa, x), xb = std::max(xb, x);
      for (double z : v.z) za = std::max(za, z);
    }
    if (ts >= tr.t_s.back()) break;
  }
  for (int f = 0; f < 2; ++f) {
    for (double y : tr.column(pose_field(f), 1))
      if (std::isfinite(y)) ya = std::min(ya, y), yb = std::max(yb, y);
  }
  if (!(xa < xb)) xa = -0.5, xb = 0.5;
  if (!(ya <= yb)) ya = yb = 0.0;
  // Wanted ranges; the frame's aspect then widens one of them (one scale for both views).
  const double want_x0 = xa - 0.35, want_x1 = xb + 0.35;
  // Below the floor a band of kGroundBand_m for the event labels.
  const double want_z0 = -kGroundBand_m, want_z1 = za + 0.06;
  const double yc = 0.5 * (ya + yb), want_y_half = 0.5 * (yb - ya) + m.hw + 0.1;
  // Lay out a frame with provisional limits, read the boxes, choose one scale (px per m) that
  // fits every wanted range, set the limits from it; twice, since tick labels move the margins.
  m.x0 = want_x0, m.x1 = want_x1, m.z0 = want_z0, m.z1 = want_z1, m.y0 = yc - want_y_half, m.y1 = yc + want_y_half;
  for (int pass = 0; pass < 3; ++pass) {
    Figure fig = m.build(tr.t_s.front(), true);
    fig.layout();
    m.side_box = fig.axes(0, 0).box();
    m.top_box = fig.axes(1, 0).box();
    const double s = std::min({m.side_box.width / (want_x1 - want_x0), m.side_box.height / (want_z1 - want_z0),
                               m.top_box.height / (2.0 * want_y_half)});
    const double xc = 0.5 * (want_x0 + want_x1);
    m.x0 = xc - 0.5 * m.side_box.width / s;
    m.x1 = xc + 0.5 * m.side_box.width / s;
    m.z0 = want_z0;
    m.z1 = want_z0 + m.side_box.height / s;
    m.y0 = yc - 0.5 * m.top_box.height / s;
    m.y1 = yc + 0.5 * m.top_box.height / s;
  }
  {
    Figure fig = m.build(tr.t_s.front(), true);
    fig.layout();
    m.side_box = fig.axes(0, 0).box();
    m.top_box = fig.axes(1, 0).box();
  }
  if (m.terrain) terrain_silhouette(*m.terrain, ya - 0.07, yb + 0.07, m.x0, m.x1, m.silhouette_x, m.silhouette_z);
}

WalkVideo::~WalkVideo() = default;

double WalkVideo::t0_s() const { return impl_->truth->t_s.front(); }
double WalkVideo::t1_s() const { return impl_->truth->t_s.back(); }
int WalkVideo::frame_count() const { return video_frame_count(t0_s(), t1_s(), impl_->opt); }
double WalkVideo::frame_time(int k) const { return t0_s() + k * impl_->opt.speed / impl_->opt.fps; }
Image WalkVideo::frame(int k) const { return render_at(frame_time(k)); }
Image WalkVideo::render_at(double t) const {
  return impl_->build(std::clamp(t, t0_s(), t1_s()), false).render();
}

PixelPoint WalkVideo::side_pixel(double x, double z) const {
  const Impl& m = *impl_;
  return {m.side_box.x + (x - m.x0) / (m.x1 - m.x0) * m.side_box.width,
          m.side_box.y + (m.z1 - z) / (m.z1 - m.z0) * m.side_box.height};
}

PixelPoint WalkVideo::top_pixel(double x, double y) const {
  const Impl& m = *impl_;
  return {m.top_box.x + (x - m.x0) / (m.x1 - m.x0) * m.top_box.width,
          m.top_box.y + (m.y1 - y) / (m.y1 - m.y0) * m.top_box.height};
}

// ---------------------------------------------------------------------------------------------
// One frame.

Figure WalkVideo::Impl::build(double t, bool for_layout) const {
  FigureOptions fo;
  fo.width_px = opt.width_px;
  fo.height_px = opt.height_px;
  fo.font_scale = std::clamp(opt.height_px / 720.0 * 0.8, 0.5, 4.0);
  Figure fig(2, 1, fo);
  fig.set_row_heights({0.60, 0.40});
  const double speed = opt.speed;
  fig.set_title(log.label + ":  t = " + fmt(t, 2) + " s  (simulated; video at " +
                (speed == 1.0 ? std::string("real time") : fmt(speed, speed < 1.0 ? 2 : 1) + "x real time") + ")");
  Axes& side = fig.axes(0, 0);
  Axes& top = fig.axes(1, 0);
  side.set_ylabel("z (up)", "m");
  side.text(x0 + 0.01 * (x1 - x0), z1 - 0.03 * (z1 - z0), "side view (x-z), the robot's right side", {60, 60, 60},
            HAlign::kLeft, VAlign::kTop);
  top.text(x0 + 0.01 * (x1 - x0), y1 - 0.05 * (y1 - y0), "top view (x-y), COG and ZMP of the last " + fmt(opt.trail_s, 1) + " s",
           {60, 60, 60}, HAlign::kLeft, VAlign::kTop);
  top.set_xlabel("x (forward)", "m");
  top.set_ylabel("y (left)", "m");
  side.set_xlim(x0, x1);
  side.set_ylim(z0, z1);
  top.set_xlim(x0, x1);
  top.set_ylim(y0, y1);
  side.set_legend(LegendLocation::kNone);
  top.set_legend(LegendLocation::kBelow);

  const ChannelData& tr = *truth;
  const std::size_t row = tr.nearest(t);
  const std::size_t trow = tel->nearest(t);

  // Legend entries: the same every frame (items named here, drawn below unnamed), so the layout
  // never moves.
  const std::vector<double> none{kNaN};
  top.polygon({kNaN, kNaN, kNaN}, {kNaN, kNaN, kNaN}, "robot (collision shapes)", kRobotTop, 0.6, Color{30, 30, 30});
  top.polygon({kNaN, kNaN, kNaN}, {kNaN, kNaN, kNaN}, "actual footprint", kFootprint, 0.3, kFootprint);
  top.polygon({kNaN, kNaN, kNaN}, {kNaN, kNaN, kNaN}, "planned footprint", {255, 255, 255}, 0.0, Color{0, 0, 0});
  top.plot(none, none, "measured COG", style(kCog, LineStyle::kSolid, 2.0, Marker::kCircle));
  top.plot(none, none, "reference COG", style(kCog, LineStyle::kDashed, 2.0));
  top.plot(none, none, "measured ZMP", style(kZmp, LineStyle::kSolid, 1.5, Marker::kSquare));
  top.plot(none, none, "reference ZMP", style(kDesired, LineStyle::kDashDot, 2.0));
  top.plot(none, none, "swing foot path", style(kSwing, LineStyle::kSolid, 2.5));
  top.scatter(none, none, "planned landing", marker_style(kTarget, Marker::kTriangle, 13.0));
  top.scatter(none, none, "contact event", marker_style(event_look(kHorizontalContact).color, Marker::kCross, 14.0, 2.5));
  if (for_layout) return fig;

  // Terrain: side silhouette; tiles from above, shaded by height.
  if (terrain) {
    draw_profile(side, silhouette_x, silhouette_z, z0, "", 0.55);
    double hmax = 0.0;
    for (const app::TerrainTile& tile : terrain->tiles)
      for (double h : tile.corner_heights_m) hmax = std::max(hmax, std::fabs(h));
    for (const app::TerrainTile& tile : terrain->tiles) {
      const double mean = 0.25 * (tile.corner_heights_m[0] + tile.corner_heights_m[1] + tile.corner_heights_m[2] +
                                  tile.corner_heights_m[3]);
      const double k = hmax > 0.0 ? std::clamp(std::fabs(mean) / hmax, 0.0, 1.0) : 0.0;
      auto mix = [&](std::uint8_t a, std::uint8_t b) { return static_cast<std::uint8_t>(std::lround(a + (b - a) * k)); };
      const Color fill{mix(236, kTerrainFill.r), mix(230, kTerrainFill.g), mix(215, kTerrainFill.b)};
      const double h = 0.5 * tile.size_m;
      top.rectangle(tile.center_xy_m[0] - h, tile.center_xy_m[1] - h, tile.center_xy_m[0] + h, tile.center_xy_m[1] + h, "",
                    fill, 1.0, kTerrainEdge);
      if (mean != 0.0 && tile.size_m * (x1 - x0) > 0.0) {
        top.text(tile.center_xy_m[0], tile.center_xy_m[1] + h - 0.02, fmt(mean * 100.0, 1) + " cm", kTerrainEdge,
                 HAlign::kCenter, VAlign::kTop);
      }
    }
  } else {
    side.hline(0.0, "", style(kTerrainEdge, LineStyle::kSolid, 2.0));
    side.text(x0 + 0.02 * (x1 - x0), 0.02, "floor z = 0 (" + terrain_why + ")", kTerrainEdge);
  }

  // Footprints so far: planned (landing targets at lift-off) and actual (true soles at the start
  // and at each landing).
  std::vector<double> px, py;
  std::vector<std::pair<int, std::size_t>> stances{{0, 0}, {1, 0}};
  for (const LoggedEvent& e : events) {
    if (e.t_s > t) break;
    if (is_landing(e.kind)) stances.push_back({e.foot, tr.nearest(e.t_s)});
    if (e.kind == kLiftOff) {
      footprint(e.target_m[0], e.target_m[1], 0.0, hl, hw, px, py);
      top.polygon(px, py, "", {255, 255, 255}, 0.0, Color{0, 0, 0});
    }
  }
  for (const auto& [foot, i] : stances) {
    const char* pf = pose_field(foot);
    const double yaw = yaw_of(tr.at(pf, i, 3), tr.at(pf, i, 4), tr.at(pf, i, 5), tr.at(pf, i, 6));
    footprint(tr.at(pf, i, 0), tr.at(pf, i, 1), yaw, hl, hw, px, py);
    top.polygon(px, py, "", kFootprint, 0.25, kFootprint);
  }

  // The robot: side view as in snapshots.png; top view translucent over the footprints.
  const std::vector<Eigen::Isometry3d> X = links_at(row);
  draw_robot(side, robot_views(shape, X, View::kSide), tr.at("waist_position_m", row, 1), 0, false, {30, 30, 30}, false, "");
  for (const ShapeView& v : robot_views(shape, X, View::kTop)) top.polygon(v.x, v.z, "", kRobotTop, 0.22, Color{70, 75, 95});

  // Swing foot: its path since its last lift-off and its current landing target.
  const int swing = static_cast<int>(tel->at("swing_foot", trow));
  if (swing == 0 || swing == 1) {
    double t_lift = tr.t_s.front();
    std::optional<std::array<double, 3>> target;
    for (const LoggedEvent& e : events) {
      if (e.t_s > t) break;
      if (e.foot != swing) continue;
      if (e.kind == kLiftOff) {
        t_lift = e.t_s;
        target = e.target_m;
      } else if (!is_landing(e.kind)) {
        target = e.target_m;  // replanned at a contact
      }
    }
    const auto [i0, i1] = rows_between(tr, t_lift, t);
    std::vector<double> sx, sy, sz;
    slice(tr, pose_field(swing), 0, i0, i1, sx);
    slice(tr, pose_field(swing), 1, i0, i1, sy);
    slice(tr, pose_field(swing), 2, i0, i1, sz);
    side.plot(sx, sz, "", style(kSwing, LineStyle::kSolid, 2.5));
    top.plot(sx, sy, "", style(kSwing, LineStyle::kSolid, 2.5));
    if (target) {
      side.scatter({(*target)[0]}, {(*target)[2]}, "", marker_style(kTarget, Marker::kTriangle, 13.0));
      top.scatter({(*target)[0]}, {(*target)[1]}, "", marker_style(kTarget, Marker::kTriangle, 13.0));
    }
  }

  // COG and ZMP: recent paths and where they are now.
  {
    const auto [i0, i1] = rows_between(*tel, t - opt.trail_s, t);
    std::vector<double> a, b, c;
    slice(*tel, "ref_cog_m", 0, i0, i1, a);
    slice(*tel, "ref_cog_m", 1, i0, i1, b);
    top.plot(a, b, "", style(kCog, LineStyle::kDashed, 2.0));
    slice(*tel, "ref_zmp_m", 0, i0, i1, a);
    slice(*tel, "ref_zmp_m", 1, i0, i1, b);
    top.plot(a, b, "", style(kDesired, LineStyle::kDashDot, 2.0));
    top.scatter({tel->at("ref_zmp_m", trow, 0)}, {tel->at("ref_zmp_m", trow, 1)}, "",
                marker_style(kDesired, Marker::kCircle, 8.0));
    slice(*tel, "measured_zmp_m", 0, i0, i1, a);
    slice(*tel, "measured_zmp_m", 1, i0, i1, b);
    if (tel->has("measured_zmp_valid")) {
      slice(*tel, "measured_zmp_valid", 0, i0, i1, c);
      for (std::size_t i = 0; i < c.size(); ++i)
        if (c[i] == 0.0) a[i] = b[i] = kNaN;
    }
    top.plot(a, b, "", style(kZmp, LineStyle::kSolid, 1.5));
    const double zx = tel->at("measured_zmp_m", trow, 0), zy = tel->at("measured_zmp_m", trow, 1);
    const bool zmp_valid = !tel->has("measured_zmp_valid") || tel->at("measured_zmp_valid", trow) != 0.0;
    slice(*tel, "measured_cog_m", 0, i0, i1, a);
    slice(*tel, "measured_cog_m", 1, i0, i1, b);
    slice(*tel, "measured_cog_m", 2, i0, i1, c);
    top.plot(a, b, "", style(kCog, LineStyle::kSolid, 2.0));
    side.plot(a, c, "", style(kCog, LineStyle::kSolid, 2.0));
    const double cx = tel->at("measured_cog_m", trow, 0), cy = tel->at("measured_cog_m", trow, 1),
                 cz = tel->at("measured_cog_m", trow, 2);
    const double ground = terrain ? app::terrain_height_at(*terrain, cx, cy) : 0.0;
    side.plot({cx, cx}, {cz, ground}, "", style(kCog, LineStyle::kDotted, 1.5));
    side.scatter({cx}, {cz}, "", marker_style(kCog, Marker::kCircle, 12.0, 3.0));
    top.scatter({cx}, {cy}, "", marker_style(kCog, Marker::kCircle, 12.0, 3.0));
    if (zmp_valid) {
      const double zg = terrain ? app::terrain_height_at(*terrain, zx, zy) : 0.0;
      side.scatter({zx}, {zg}, "", marker_style(kZmp, Marker::kSquare, 10.0, 2.5));
      top.scatter({zx}, {zy}, "", marker_style(kZmp, Marker::kSquare, 10.0, 2.5));
    }
  }

  // Contact events of the last event_hold_s: marker where the sole was, label above it.
  std::vector<std::vector<std::pair<double, double>>> rows(3);  // x intervals taken per label row
  for (const LoggedEvent& e : events) {
    if (e.t_s > t) break;
    if (e.t_s < t - opt.event_hold_s) continue;
    const EventLook look = event_look(e.kind);
    const bool reactive = e.kind != kLiftOff && e.kind != kLanding;
    const Marker mk = reactive ? Marker::kCross : (e.kind == kLiftOff ? Marker::kTriangle : Marker::kSquare);
    const SeriesStyle ms = marker_style(look.color, mk, reactive ? 16.0 : 11.0, reactive ? 3.0 : 2.0);
    side.scatter({e.position_m[0]}, {e.position_m[2]}, "", ms);
    top.scatter({e.position_m[0]}, {e.position_m[1]}, "", ms);
    const std::string label = event_label(e) + " " + fmt(e.t_s, 2) + " s";
    // Labels in the band under the floor, starting under the event: the first of three rows where
    // the label does not run into another (its width estimated from the Hershey font's advance).
    const double px_per_m = side_box.width / (x1 - x0);
    const double w_m = (static_cast<double>(label.size()) * 7.5 * fig.options().font_scale / 0.8 + 6.0) / px_per_m;
    const double lx = e.position_m[0] - 0.01;
    std::size_t r = 0;
    for (; r + 1 < rows.size(); ++r) {
      bool free = true;
      for (const auto& [a0, a1] : rows[r])
        if (lx < a1 && a0 < lx + w_m) free = false;
      if (free) break;
    }
    rows[r].push_back({lx, lx + w_m});
    side.text(lx, -0.04 - 0.06 * static_cast<double>(r), label, look.color, HAlign::kLeft, VAlign::kCenter);
  }
  return fig;
}

// ---------------------------------------------------------------------------------------------
// Writing.

namespace {

/// Throws InputError when the folder of `path` does not exist or is not a folder.
void require_folder(const std::string& path, const char* what) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(path + ": cannot write the " + what + ": the folder " + dir.string() + " does not exist");
  }
}

/// A MissingData from WalkVideo as an InputError naming the log.
template <class F>
auto with_log_named(const WalkLog& log, F make) {
  try {
    return make();
  } catch (const MissingData& e) {
    throw InputError(log.path + ": cannot render the video: the log has no " + e.missing());
  }
}

}  // namespace

VideoReport write_walk_video(const WalkLog& log, const std::string& path, const VideoOptions& options, std::ostream* out) {
  options.validate();
  require_folder(path, "video");
  const auto video = with_log_named(log, [&] { return std::make_unique<WalkVideo>(log, options); });
  const int fourcc = cv::VideoWriter::fourcc(options.codec[0], options.codec[1], options.codec[2], options.codec[3]);
  cv::VideoWriter writer;
  {
    // FFmpeg's own complaints would come before ours and say less; ours names the path.
    const auto level = cv::utils::logging::getLogLevel();
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    writer.open(path, cv::CAP_FFMPEG, fourcc, options.fps, cv::Size(options.width_px, options.height_px), true);
    cv::utils::logging::setLogLevel(level);
  }
  if (!writer.isOpened()) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
    throw InputError(path + ": OpenCV's video writer (FFmpeg) does not open it with codec '" + options.codec +
                     "': the path is not writable, or the codec or the container of the extension is unknown "
                     "(mp4v with .mp4, MJPG with .avi)");
  }
  VideoReport rep;
  rep.path = path;
  rep.width_px = options.width_px;
  rep.height_px = options.height_px;
  const int n = video->frame_count();
  try {
    for (int k = 0; k < n; ++k) {
      const Image im = video->frame(k);
      cv::Mat rgb(im.height, im.width, CV_8UC3, const_cast<std::uint8_t*>(im.rgb.data()));
      cv::Mat bgr;
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      writer.write(bgr);
    }
    writer.release();
  } catch (...) {
    writer.release();
    std::error_code ec;
    std::filesystem::remove(path, ec);
    throw;
  }
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) == 0 || ec) {
    throw InputError(path + ": the video writer wrote nothing (disk full?)");
  }
  rep.frames = n;
  rep.t0_s = video->frame_time(0);
  rep.t1_s = video->frame_time(n - 1);
  if (out) {
    *out << "  wrote " << path << " (" << n << " frames of " << options.width_px << "x" << options.height_px << " at "
         << fmt(options.fps, 1) << " fps, simulated " << fmt(rep.t0_s, 2) << "-" << fmt(rep.t1_s, 2) << " s at "
         << fmt(options.speed, 2) << "x real time, codec " << options.codec << ")\n";
  }
  return rep;
}

void write_walk_video_frame(const WalkLog& log, double t_s, const std::string& png_path, const VideoOptions& options,
                            std::ostream* out) {
  options.validate();
  require_folder(png_path, "frame");
  const auto video = with_log_named(log, [&] { return std::make_unique<WalkVideo>(log, options); });
  write_file(png_path, encode_png(video->render_at(t_s), 6));
  if (out) *out << "  wrote " << png_path << " (the video frame at " << fmt(std::clamp(t_s, video->t0_s(), video->t1_s()), 2) << " s)\n";
}

}  // namespace biped::plot
