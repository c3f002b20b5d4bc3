#include "app/scene_messages.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

namespace biped::app {
namespace {

const char* const kSeparator =
    "================================================================================\n";

// ROS Noetic definitions (comments dropped), in the order a bag's message_definition lists them.
const char* const kHeader =
    "uint32 seq\n"
    "time stamp\n"
    "string frame_id\n";
const char* const kVector3 =
    "float64 x\n"
    "float64 y\n"
    "float64 z\n";
const char* const kPoint = kVector3;
const char* const kQuaternion =
    "float64 x\n"
    "float64 y\n"
    "float64 z\n"
    "float64 w\n";

std::string section(const char* name, const char* body) { return std::string(kSeparator) + "MSG: " + name + "\n" + body; }

}  // namespace

const std::string& tf_message_definition() {
  static const std::string def =
      std::string("geometry_msgs/TransformStamped[] transforms\n") +
      section("geometry_msgs/TransformStamped",
              "Header header\n"
              "string child_frame_id\n"
              "Transform transform\n") +
      section("std_msgs/Header", kHeader) +
      section("geometry_msgs/Transform",
              "Vector3 translation\n"
              "Quaternion rotation\n") +
      section("geometry_msgs/Vector3", kVector3) + section("geometry_msgs/Quaternion", kQuaternion);
  return def;
}

const std::string& string_definition() {
  static const std::string def = "string data\n";
  return def;
}

const std::string& marker_array_definition() {
  static const std::string def =
      std::string("Marker[] markers\n") +
      section("visualization_msgs/Marker",
              "uint8 ARROW=0\n"
              "uint8 CUBE=1\n"
              "uint8 SPHERE=2\n"
              "uint8 CYLINDER=3\n"
              "uint8 LINE_STRIP=4\n"
              "uint8 LINE_LIST=5\n"
              "uint8 CUBE_LIST=6\n"
              "uint8 SPHERE_LIST=7\n"
              "uint8 POINTS=8\n"
              "uint8 TEXT_VIEW_FACING=9\n"
              "uint8 MESH_RESOURCE=10\n"
              "uint8 TRIANGLE_LIST=11\n"
              "\n"
              "uint8 ADD=0\n"
              "uint8 MODIFY=0\n"
              "uint8 DELETE=2\n"
              "uint8 DELETEALL=3\n"
              "\n"
              "Header header\n"
              "string ns\n"
              "int32 id\n"
              "int32 type\n"
              "int32 action\n"
              "geometry_msgs/Pose pose\n"
              "geometry_msgs/Vector3 scale\n"
              "std_msgs/ColorRGBA color\n"
              "duration lifetime\n"
              "bool frame_locked\n"
              "geometry_msgs/Point[] points\n"
              "std_msgs/ColorRGBA[] colors\n"
              "string text\n"
              "string mesh_resource\n"
              "bool mesh_use_embedded_materials\n") +
      section("std_msgs/Header", kHeader) +
      section("geometry_msgs/Pose",
              "Point position\n"
              "Quaternion orientation\n") +
      section("geometry_msgs/Point", kPoint) + section("geometry_msgs/Quaternion", kQuaternion) +
      section("geometry_msgs/Vector3", kVector3) +
      section("std_msgs/ColorRGBA",
              "float32 r\n"
              "float32 g\n"
              "float32 b\n"
              "float32 a\n");
  return def;
}

// ---- serialization ---------------------------------------------------------------------------

void Ros1Buffer::put(const void* p, std::size_t n) {
  const std::size_t at = bytes_.size();
  bytes_.resize(at + n);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  std::memcpy(bytes_.data() + at, p, n);
#else
  const auto* b = static_cast<const std::uint8_t*>(p);
  for (std::size_t i = 0; i < n; ++i) bytes_[at + i] = b[n - 1 - i];
#endif
}

void Ros1Buffer::str(const std::string& s) {
  u32(static_cast<std::uint32_t>(s.size()));
  bytes_.insert(bytes_.end(), s.begin(), s.end());
}

void Ros1Buffer::time_ns(std::uint64_t ns) {
  u32(static_cast<std::uint32_t>(ns / 1'000'000'000ull));
  u32(static_cast<std::uint32_t>(ns % 1'000'000'000ull));
}

namespace {

void header(Ros1Buffer* b, std::uint64_t t_ns, const std::string& frame_id) {
  b->u32(0);
  b->time_ns(t_ns);
  b->str(frame_id);
}

void pose(Ros1Buffer* b, const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(X.linear()).normalized();  // an isometry: linear() is the rotation
  b->f64(X.translation().x());
  b->f64(X.translation().y());
  b->f64(X.translation().z());
  b->f64(q.x());
  b->f64(q.y());
  b->f64(q.z());
  b->f64(q.w());
}

}  // namespace

namespace {

// One parent link -> child link transform of link l (world -> waist for the root).
void link_transform(const RobotModel& model, const std::vector<Eigen::Isometry3d>& X_W_links, std::size_t l,
                    std::uint64_t t_ns, Ros1Buffer* out) {
  const int pj = model.links[l].parent_joint;
  const int parent = pj < 0 ? -1 : model.joints[static_cast<std::size_t>(pj)].parent_link;
  header(out, t_ns, parent < 0 ? SceneTopics::kWorldFrame : model.links[static_cast<std::size_t>(parent)].name);
  out->str(model.links[l].name);
  // Relative to the parent: nearly constant translations (the joint offsets), which compress.
  pose(out, parent < 0 ? X_W_links[l] : X_W_links[static_cast<std::size_t>(parent)].inverse() * X_W_links[l]);
}

bool rigid(const std::vector<bool>& rigid_to_parent, std::size_t l) {
  assert(rigid_to_parent.size() == 0 || l < rigid_to_parent.size());
  return l > 0 && l < rigid_to_parent.size() && rigid_to_parent[l];
}

}  // namespace

void encode_tf(const RobotModel& model, const std::vector<Eigen::Isometry3d>& X_W_links,
               const std::vector<bool>& rigid_to_parent, std::uint64_t t_ns, Ros1Buffer* out) {
  out->clear();
  std::uint32_t n = 0;
  for (std::size_t l = 0; l < model.links.size(); ++l) n += rigid(rigid_to_parent, l) ? 0 : 1;
  out->u32(n);
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    if (!rigid(rigid_to_parent, l)) link_transform(model, X_W_links, l, t_ns, out);
  }
}

void encode_tf_static(const RobotModel& model, const std::vector<Eigen::Isometry3d>& X_W_links,
                      const std::vector<bool>& rigid_to_parent, std::uint64_t t_ns, Ros1Buffer* out) {
  out->clear();
  std::uint32_t n = static_cast<std::uint32_t>(model.frames.size());
  for (std::size_t l = 0; l < model.links.size(); ++l) n += rigid(rigid_to_parent, l) ? 1 : 0;
  out->u32(n);
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    if (rigid(rigid_to_parent, l)) link_transform(model, X_W_links, l, t_ns, out);
  }
  for (const Frame& f : model.frames) {
    header(out, t_ns, model.links[static_cast<std::size_t>(f.link)].name);
    out->str(f.name);
    pose(out, f.X_LF);
  }
}

void encode_string(const std::string& text, Ros1Buffer* out) {
  out->clear();
  out->str(text);
}

void encode_marker_array(const std::vector<Marker>& markers, std::uint64_t t_ns, Ros1Buffer* out) {
  out->clear();
  out->u32(static_cast<std::uint32_t>(markers.size()));
  for (const Marker& m : markers) {
    header(out, t_ns, m.frame_id);
    out->str(m.ns);
    out->i32(m.id);
    out->i32(m.type);
    out->i32(m.action);
    pose(out, m.pose);
    out->f64(m.scale.x());
    out->f64(m.scale.y());
    out->f64(m.scale.z());
    for (float c : m.rgba) out->f32(c);
    out->time_ns(m.lifetime_ns);
    out->u8(m.frame_locked ? 1 : 0);
    out->u32(static_cast<std::uint32_t>(m.points.size()));
    for (const Eigen::Vector3d& p : m.points) {
      out->f64(p.x());
      out->f64(p.y());
      out->f64(p.z());
    }
    out->u32(0);  // no per-point colours
    out->str(m.text);
    out->str("");  // mesh_resource
    out->u8(0);    // mesh_use_embedded_materials
  }
}

// ---- markers ---------------------------------------------------------------------------------

std::vector<Marker> link_shape_markers(const RobotModel& model) {
  std::vector<Marker> out;
  std::int32_t id = 0;
  for (const Link& l : model.links) {
    for (const Geometry& g : l.collisions) {
      Marker m;
      m.frame_id = l.name;
      m.ns = "robot";
      m.frame_locked = true;
      m.rgba = {0.72f, 0.74f, 0.78f, 1.0f};
      m.pose = g.X_LG;
      switch (g.type) {
        case Geometry::Type::kBox:
          m.type = Marker::kCube;
          m.scale = g.box_size_m;
          break;
        case Geometry::Type::kCylinder:
          m.type = Marker::kCylinder;
          m.scale = {2 * g.radius_m, 2 * g.radius_m, g.length_m};
          break;
        case Geometry::Type::kSphere:
          m.type = Marker::kSphere;
          m.scale = Eigen::Vector3d::Constant(2 * g.radius_m);
          break;
        case Geometry::Type::kCapsule: {
          m.type = Marker::kCylinder;
          m.scale = {2 * g.radius_m, 2 * g.radius_m, g.length_m};
          for (double side : {-0.5, 0.5}) {  // the two end caps
            Marker cap = m;
            cap.type = Marker::kSphere;
            cap.scale = Eigen::Vector3d::Constant(2 * g.radius_m);
            cap.pose = g.X_LG * Eigen::Translation3d(0, 0, side * g.length_m);
            cap.id = id++;
            out.push_back(cap);
          }
          break;
        }
      }
      m.id = id++;
      out.push_back(m);
    }
  }
  return out;
}

std::vector<Marker> terrain_markers(const std::vector<TerrainTile>& tiles) {
  std::vector<Marker> out;
  if (tiles.empty()) return out;
  Marker m;
  m.ns = "terrain";
  m.type = Marker::kTriangleList;
  m.rgba = {0.55f, 0.45f, 0.33f, 1.0f};
  for (const TerrainTile& t : tiles) {
    const double h = 0.5 * t.size_m, cx = t.center_xy_m[0], cy = t.center_xy_m[1];
    const std::array<Eigen::Vector2d, 4> c = {Eigen::Vector2d(cx - h, cy - h), Eigen::Vector2d(cx + h, cy - h),
                                              Eigen::Vector2d(cx + h, cy + h), Eigen::Vector2d(cx - h, cy + h)};
    auto top = [&](int i) { return Eigen::Vector3d(c[i].x(), c[i].y(), t.corner_heights_m[static_cast<std::size_t>(i)]); };
    auto bottom = [&](int i) { return Eigen::Vector3d(c[i].x(), c[i].y(), 0.0); };
    // Top: split along the (-x,-y)-(+x,+y) diagonal (corners 0 and 2), counter-clockwise from above.
    for (int i : {0, 1, 2, 0, 2, 3}) m.points.push_back(top(i));
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      for (const Eigen::Vector3d& p : {bottom(i), bottom(j), top(j), bottom(i), top(j), top(i)}) m.points.push_back(p);
    }
  }
  out.push_back(m);
  return out;
}

// ---- the scene recorder ------------------------------------------------------------------------

SceneRecorder::SceneRecorder(const RobotModel& model, std::vector<TerrainTile> tiles, const SceneParams& params)
    : params_(params), tiles_(std::move(tiles)) {
  static_markers_ = link_shape_markers(model);
  for (Marker& m : terrain_markers(tiles_)) static_markers_.push_back(std::move(m));
  // The footprint rectangle: the box of the sole's link nearest the sole frame (its foot plate).
  const int sole = model.frame_index(FrameNames::kRightSole);
  if (sole >= 0) {
    const Frame& f = model.frames[static_cast<std::size_t>(sole)];
    double best = std::numeric_limits<double>::infinity();
    for (const Geometry& g : model.links[static_cast<std::size_t>(f.link)].collisions) {
      const double d = (g.X_LG.translation() - f.X_LF.translation()).norm();
      if (g.type == Geometry::Type::kBox && d < best) {
        best = d;
        params_.sole_size_m = {g.box_size_m.x(), g.box_size_m.y()};
      }
    }
  }
}

double SceneRecorder::ground_z(double x, double y) const { return terrain_height_at(tiles_, x, y); }

namespace {
Marker sphere(const char* ns, const Eigen::Vector3d& p, double d, std::array<float, 4> rgba) {
  Marker m;
  m.ns = ns;
  m.type = Marker::kSphere;
  m.pose = Eigen::Translation3d(p) * Eigen::Isometry3d::Identity();
  m.scale = Eigen::Vector3d::Constant(d);
  m.rgba = rgba;
  return m;
}

Marker footprint(const char* ns, std::int32_t id, const Eigen::Isometry3d& X_W_sole, const std::array<double, 2>& size,
                 std::array<float, 4> rgba) {
  Marker m;
  m.ns = ns;
  m.id = id;
  m.type = Marker::kLineStrip;
  m.pose = X_W_sole;
  m.scale = {0.004, 0.0, 0.0};  // line width
  m.rgba = rgba;
  const double hx = 0.5 * size[0], hy = 0.5 * size[1], z = 0.001;
  m.points = {{-hx, -hy, z}, {hx, -hy, z}, {hx, hy, z}, {-hx, hy, z}, {-hx, -hy, z}};
  return m;
}

constexpr std::array<float, 4> kRefCog{0.1f, 0.4f, 1.0f, 1.0f}, kMeasCog{0.0f, 0.8f, 0.9f, 1.0f};
constexpr std::array<float, 4> kRefZmp{1.0f, 0.3f, 0.1f, 1.0f}, kMeasZmp{1.0f, 0.85f, 0.0f, 1.0f};
}  // namespace

void SceneRecorder::add_dynamic(const controller::Telemetry& tel) {
  const Eigen::Vector3d ref_cog(tel.ref_cog_m[0], tel.ref_cog_m[1], tel.com_command_m[2]);
  const Eigen::Vector3d meas_cog(tel.measured_cog_m[0], tel.measured_cog_m[1], tel.measured_cog_m[2]);
  const Eigen::Vector3d ref_zmp(tel.ref_zmp_m[0], tel.ref_zmp_m[1], ground_z(tel.ref_zmp_m[0], tel.ref_zmp_m[1]) + 0.003);
  const Eigen::Vector3d meas_zmp(tel.measured_zmp_m[0], tel.measured_zmp_m[1],
                                 ground_z(tel.measured_zmp_m[0], tel.measured_zmp_m[1]) + 0.003);
  const std::array<Eigen::Vector3d, 4> sample = {ref_cog, meas_cog, ref_zmp, meas_zmp};
  // Path pieces: ids cycle so that a new piece replaces the one a path length older.
  const std::uint64_t ring = params_.path_length_ns / params_.dynamic_period_ns + 1;
  const char* const names[4] = {"cog_reference", "cog_measured", "zmp_reference", "zmp_measured"};
  const std::array<float, 4> colors[4] = {kRefCog, kMeasCog, kRefZmp, kMeasZmp};
  const bool valid[4] = {true, true, true, tel.measured_zmp_valid != 0};
  for (int i = 0; i < 4; ++i) {
    const std::size_t q = static_cast<std::size_t>(i);
    Marker s = sphere(names[i], sample[q], i < 2 ? 0.04 : 0.025, colors[i]);
    if (!valid[i]) s.action = Marker::kDelete;
    markers_.push_back(s);
    if (samples_ == 0) continue;  // a piece needs the previous sample
    Marker p;
    p.ns = std::string(names[i]) + "_path";
    p.id = static_cast<std::int32_t>(samples_ % ring);
    p.type = Marker::kLineStrip;
    p.scale = {0.004, 0.0, 0.0};
    p.rgba = colors[i];
    p.points = {last_sample_[q], sample[q]};
    markers_.push_back(p);
  }
  last_sample_ = sample;
  ++samples_;
  Marker poly;
  poly.ns = "support_polygon";
  poly.type = Marker::kLineStrip;
  poly.scale = {0.005, 0.0, 0.0};
  poly.rgba = {0.2f, 0.9f, 0.3f, 1.0f};
  const int n = std::clamp(tel.support_vertex_count, 0, controller::kTelemetryPolygonVertices);
  for (int i = 0; i <= n && n > 0; ++i) {
    const double x = tel.support_polygon_m[static_cast<std::size_t>(2 * (i % n))];
    const double y = tel.support_polygon_m[static_cast<std::size_t>(2 * (i % n) + 1)];
    poly.points.emplace_back(x, y, ground_z(x, y) + 0.002);
  }
  if (poly.points.size() < 2) poly.action = Marker::kDelete;
  markers_.push_back(poly);
}

std::pair<std::size_t, std::size_t> SceneRecorder::planned_window(std::size_t planned_count,
                                                                  std::size_t steps_completed) const {
  const std::size_t first = std::min(steps_completed, planned_count);
  return {first, std::min(planned_count, first + 2 + params_.footprints_ahead)};
}

void SceneRecorder::add_footprints(const std::vector<controller::Footprint>& planned,
                                   std::pair<std::size_t, std::size_t> window) {
  for (const char* ns : {"footprints_planned", "footprints_actual"}) {
    Marker clear;
    clear.ns = ns;
    clear.action = Marker::kDeleteAll;
    markers_.push_back(clear);
  }
  for (std::size_t i = window.first; i < window.second; ++i) {
    const Eigen::Isometry3d X(Eigen::Translation3d(planned[i].sole_m));
    markers_.push_back(footprint("footprints_planned", static_cast<std::int32_t>(i), X, params_.sole_size_m,
                                 planned[i].foot == kRight ? std::array<float, 4>{0.9f, 0.3f, 0.3f, 0.8f}
                                                           : std::array<float, 4>{0.3f, 0.5f, 0.95f, 0.8f}));
  }
  const std::size_t shown = std::min(actual_footprints_.size(), params_.landings_shown);
  markers_.insert(markers_.end(), actual_footprints_.end() - static_cast<std::ptrdiff_t>(shown),
                  actual_footprints_.end());
}

SceneRecorder::Due SceneRecorder::step(std::uint64_t t_ns, const controller::Telemetry& tel,
                                       const controller::Event* events, int event_count,
                                       const std::vector<controller::Footprint>& planned,
                                       const std::array<Eigen::Isometry3d, 2>& X_W_sole) {
  Due due;
  if (!started_) {
    encode_marker_array(static_markers_, t_ns, &static_out_);
    due.static_markers = true;
  }
  markers_.clear();
  const std::size_t actual_before = actual_footprints_.size();
  for (int e = 0; e < event_count; ++e) {
    const controller::Event& ev = events[e];
    const Eigen::Vector3d at(ev.position_m[0], ev.position_m[1], ev.position_m[2]);
    if (ev.kind == static_cast<int>(controller::EventKind::kLanding)) {
      // Where the foot really is when its landing is detected (ground truth).
      actual_footprints_.push_back(footprint("footprints_actual", static_cast<std::int32_t>(actual_footprints_.size()),
                                             X_W_sole[static_cast<std::size_t>(ev.foot == kLeft ? 1 : 0)],
                                             params_.sole_size_m, {1.0f, 1.0f, 1.0f, 1.0f}));
    }
    if (ev.kind == static_cast<int>(controller::EventKind::kLiftOff)) continue;  // not a contact
    Marker dot = sphere("contact_events", at, 0.03, {1.0f, 0.1f, 0.6f, 1.0f});
    dot.id = event_id_;
    dot.lifetime_ns = params_.event_lifetime_ns;
    Marker label = dot;
    label.ns = "contact_event_labels";
    label.type = Marker::kTextViewFacing;
    label.pose = Eigen::Translation3d(at + Eigen::Vector3d(0, 0, 0.08)) * Eigen::Isometry3d::Identity();
    label.scale = {0.0, 0.0, 0.05};  // text height
    label.rgba = {1.0f, 1.0f, 1.0f, 1.0f};
    label.text = std::string(foot_name(ev.foot)) + " " +
                 controller::event_kind_name(static_cast<controller::EventKind>(ev.kind)) +
                 (ev.axis >= 0 ? std::string(" ") + "xyz"[ev.axis] : std::string()) + " t=" +
                 std::to_string(ev.t_s).substr(0, std::to_string(ev.t_s).find('.') + 4) + " s";
    ++event_id_;
    markers_.push_back(dot);
    markers_.push_back(label);
  }
  if (!started_ || t_ns >= next_dynamic_ns_) {
    next_dynamic_ns_ = t_ns + params_.dynamic_period_ns;
    add_dynamic(tel);
  }
  if (!markers_.empty()) {
    encode_marker_array(markers_, t_ns, &scene_out_);
    due.scene = true;
  }
  // The footprints shown, again whenever they changed (a seek shows the latest message).
  const std::pair<std::size_t, std::size_t> window =
      planned_window(planned.size(), static_cast<std::size_t>(std::max(0, tel.step_index)));
  bool changed = !started_ || actual_footprints_.size() != actual_before || window != window_sent_;
  for (std::size_t i = window.first; !changed && i < window.second; ++i) {
    changed = planned[i].foot != planned_sent_[i].foot || planned[i].sole_m != planned_sent_[i].sole_m;
  }
  if (changed) {
    markers_.clear();
    add_footprints(planned, window);
    planned_sent_ = planned;
    window_sent_ = window;
    encode_marker_array(markers_, t_ns, &footprints_out_);
    due.footprints = true;
  }
  started_ = true;
  return due;
}

}  // namespace biped::app
