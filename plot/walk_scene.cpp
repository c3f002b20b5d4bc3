#include "plot/walk_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <set>

#include "base/input_error.h"
#include "robot/urdf_loader.h"

namespace biped::plot::scene {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Convex hull (counter-clockwise) of 2-D points.
std::vector<std::pair<double, double>> hull(std::vector<std::pair<double, double>> pts) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<std::pair<double, double>> h(2 * pts.size());
  std::size_t k = 0;
  auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
  };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace

std::string fmt(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

SeriesStyle style(const Color& c, LineStyle line, double width, Marker m) {
  SeriesStyle s;
  s.color = c;
  s.line = line;
  s.width_px = width;
  s.marker = m;
  return s;
}

SeriesStyle marker_style(const Color& c, Marker m, double size, double width) {
  SeriesStyle s;
  s.color = c;
  s.line = LineStyle::kNone;
  s.marker = m;
  s.marker_size_px = size;
  s.width_px = width;
  return s;
}

/// The terrain of a run from its scenario metadata; nullopt when the log lacks it or it does not
/// parse (with the reason in `why`).
std::optional<app::Terrain> terrain_of(const WalkLog& log, std::string* why) {
  const std::optional<std::string> yaml = log.meta("scenario", "effective_yaml");
  if (!yaml) {
    *why = "terrain unknown: no scenario metadata";
    return std::nullopt;
  }
  try {
    return app::scenario_from_text(*yaml, log.label + " (log scenario)").terrain;
  } catch (const InputError&) {
    *why = "terrain unknown: scenario metadata does not load";
    return std::nullopt;
  }
}

/// Terrain height profile along x at lateral position y: x samples with the tile edges kept
/// sharp (two samples 1e-6 m apart at each edge).
void terrain_profile(const app::Terrain& terrain, double y, double x0, double x1, std::vector<double>& xs,
                     std::vector<double>& zs) {
  std::set<double> xset;
  const int n = std::max(2, static_cast<int>(std::ceil((x1 - x0) / 0.002)));
  for (int i = 0; i <= n; ++i) xset.insert(x0 + (x1 - x0) * i / n);
  for (const app::TerrainTile& t : terrain.tiles) {
    for (double e : {t.center_xy_m[0] - 0.5 * t.size_m, t.center_xy_m[0] + 0.5 * t.size_m}) {
      if (e - 1e-6 > x0 && e + 1e-6 < x1) {
        xset.insert(e - 1e-6);
        xset.insert(e + 1e-6);
      }
    }
  }
  xs.assign(xset.begin(), xset.end());
  zs.resize(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) zs[i] = app::terrain_height_at(terrain, xs[i], y);
}

/// Side silhouette of the terrain: the highest point over y in [y0, y1] at each x.
void terrain_silhouette(const app::Terrain& terrain, double y0, double y1, double x0, double x1,
                        std::vector<double>& xs, std::vector<double>& zs) {
  std::vector<double> zrow;
  terrain_profile(terrain, y0, x0, x1, xs, zs);
  const int ny = std::max(1, static_cast<int>(std::ceil((y1 - y0) / 0.01)));
  for (int j = 1; j <= ny; ++j) {
    const double y = y0 + (y1 - y0) * j / ny;
    for (std::size_t i = 0; i < xs.size(); ++i) zs[i] = std::max(zs[i], app::terrain_height_at(terrain, xs[i], y));
  }
}

/// Draws a terrain profile as a filled block down to z_bottom.
void draw_profile(Axes& ax, const std::vector<double>& xs, const std::vector<double>& zs, double z_bottom,
                  const std::string& name, double alpha) {
  std::vector<double> px = xs, pz = zs;
  px.push_back(xs.back());
  pz.push_back(z_bottom);
  px.push_back(xs.front());
  pz.push_back(z_bottom);
  ax.polygon(px, pz, name, kTerrainFill, alpha, kTerrainEdge);
}

const char* pose_field(int foot) { return foot == 0 ? "right_sole_pose" : "left_sole_pose"; }

double yaw_of(double w, double x, double y, double z) {
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

/// Half length and half width of the sole (from the URDF's sole link box; HRP-2 defaults).
std::pair<double, double> sole_half_size(const WalkLog& log) {
  double hl = 0.1086, hw = 0.069;
  if (!log.urdf_xml) return {hl, hw};
  try {
    const RobotModel m = parse_urdf(*log.urdf_xml, log.path + " (robot.urdf attachment)");
    const int fi = m.frame_index(FrameNames::kRightSole);
    if (fi < 0) return {hl, hw};
    for (const Geometry& g : m.links[static_cast<std::size_t>(m.frames[static_cast<std::size_t>(fi)].link)].collisions) {
      if (g.type == Geometry::Type::kBox) {
        hl = 0.5 * g.box_size_m.x();
        hw = 0.5 * g.box_size_m.y();
      }
    }
  } catch (const InputError&) {
  }
  return {hl, hw};
}

/// A rectangle of half sizes (hl, hw) at (x, y) rotated by yaw, as polygon vertices.
void footprint(double x, double y, double yaw, double hl, double hw, std::vector<double>& px, std::vector<double>& py) {
  px.clear();
  py.clear();
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double cx[4] = {-hl, hl, hl, -hl}, cy[4] = {-hw, -hw, hw, hw};
  for (int k = 0; k < 4; ++k) {
    px.push_back(x + c * cx[k] - s * cy[k]);
    py.push_back(y + s * cx[k] + c * cy[k]);
  }
}


EventLook event_look(int kind) {
  switch (kind) {
    case kLiftOff: return {{110, 110, 110}, "lift"};
    case kLanding: return {{0, 0, 0}, "land"};
    case kHorizontalContact: return {{190, 0, 0}, "hit"};
    case kHorizontalRelease: return {{190, 90, 90}, "free"};
    case kEarlyLanding: return {{120, 0, 140}, "early"};
    case kLateLanding: return {{120, 0, 140}, "late"};
    default: return {{90, 90, 90}, "?"};
  }
}

std::string event_label(const LoggedEvent& e) {
  std::string s = std::string(foot_letter(e.foot)) + " " + event_look(e.kind).word;
  if ((e.kind == kHorizontalContact || e.kind == kHorizontalRelease) && e.axis >= 0 && e.axis <= 2)
    s += std::string(" ") + "xyz"[e.axis];
  return s;
}



RobotShape robot_shape(const RobotModel& m) {
  RobotShape s;
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    for (const Geometry& g : m.links[l].collisions) {
      std::vector<Eigen::Vector3d> p;
      if (g.type == Geometry::Type::kBox) {
        for (int c = 0; c < 8; ++c) {
          p.push_back(Eigen::Vector3d((c & 1) ? 0.5 : -0.5, (c & 2) ? 0.5 : -0.5, (c & 4) ? 0.5 : -0.5)
                          .cwiseProduct(g.box_size_m));
        }
      } else {
        const double half = g.type == Geometry::Type::kSphere ? 0.0 : 0.5 * g.length_m;
        const int n = 16;
        for (int k = 0; k < n; ++k) {
          const double a = 2.0 * kPi * k / n;
          for (double z : {-half, half}) {
            p.push_back(Eigen::Vector3d(g.radius_m * std::cos(a), g.radius_m * std::sin(a), z));
            if (g.type != Geometry::Type::kCylinder) {
              // Spheres and capsule ends: also the circles in the two other planes.
              p.push_back(Eigen::Vector3d(g.radius_m * std::cos(a), 0.0, z + g.radius_m * std::sin(a)));
              p.push_back(Eigen::Vector3d(0.0, g.radius_m * std::cos(a), z + g.radius_m * std::sin(a)));
            }
          }
        }
      }
      for (auto& q : p) q = g.X_LG * q;
      s.link.push_back(l);
      s.points_L.push_back(std::move(p));
    }
  }
  return s;
}


namespace {

Eigen::Isometry3d pose_xyz_wxyz(const double* p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  X.linear() = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized().toRotationMatrix();
  return X;
}

Eigen::Isometry3d pose_xyz_xyzw(const std::array<double, 7>& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  X.linear() = Eigen::Quaterniond(p[6], p[3], p[4], p[5]).normalized().toRotationMatrix();
  return X;
}

Eigen::Isometry3d unknown_pose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation().setConstant(std::numeric_limits<double>::quiet_NaN());
  return X;
}

}  // namespace

LinkPoses::LinkPoses(const WalkLog& log, const RobotModel& model) : log_(log), model_(model) {
  const ChannelData* truth = log.has_channel("/truth") ? &log.channel("/truth") : nullptr;
  if (truth && truth->has("link_poses") && truth->field("link_poses").width == 7 * model.links.size()) {
    source_ = Source::kTruth;
    return;
  }
  if (!log.tf.t_s.empty()) {
    tf_frame_of_link_.resize(model.links.size());
    bool all = true;
    for (std::size_t l = 0; l < model.links.size(); ++l) {
      tf_frame_of_link_[l] = log.tf.frame_index(model.links[l].name);
      all = all && tf_frame_of_link_[l] >= 0;
    }
    if (all) {
      source_ = Source::kTf;
      return;
    }
  }
  if (truth && truth->has("waist_position_m") && truth->has("waist_orientation_wxyz") && log.has_channel("/sensors") &&
      log.channel("/sensors").has("q_rad") && log.channel("/sensors").field("q_rad").width == kNumJoints) {
    source_ = Source::kKinematics;
    return;
  }
  throw MissingData("link poses for the " + std::to_string(model.links.size()) +
                        " links of robot.urdf (channel /tf with every link, field 'link_poses' of channel /truth, or "
                        "joint angles: field 'q_rad' of channel /sensors with the waist pose of /truth)",
                    log.label);
}

const char* LinkPoses::source() const {
  switch (source_) {
    case Source::kTruth: return "/truth link_poses";
    case Source::kTf: return "/tf";
    case Source::kKinematics: return "joint angles";
  }
  return "";
}

std::vector<Eigen::Isometry3d> LinkPoses::at(double t_s) const {
  std::vector<Eigen::Isometry3d> X(model_.links.size(), Eigen::Isometry3d::Identity());
  if (source_ == Source::kTruth) {
    const ChannelData& truth = log_.channel("/truth");
    const FieldColumn& lp = truth.field("link_poses");
    const std::size_t row = truth.nearest(t_s);
    for (std::size_t l = 0; l < X.size(); ++l) {
      const double* p = &lp.values[row * lp.width + 7 * l];
      X[l] = std::isfinite(p[0]) ? pose_xyz_wxyz(p) : unknown_pose();
    }
    return X;
  }
  if (source_ == Source::kKinematics) {
    const ChannelData& truth = log_.channel("/truth");
    const ChannelData& sensors = log_.channel("/sensors");
    const std::size_t row = truth.nearest(t_s), srow = sensors.nearest(t_s);
    const double p[7] = {truth.at("waist_position_m", row, 0),       truth.at("waist_position_m", row, 1),
                         truth.at("waist_position_m", row, 2),       truth.at("waist_orientation_wxyz", row, 0),
                         truth.at("waist_orientation_wxyz", row, 1), truth.at("waist_orientation_wxyz", row, 2),
                         truth.at("waist_orientation_wxyz", row, 3)};
    std::array<double, kNumJoints> q{};
    for (std::size_t j = 0; j < q.size(); ++j) q[j] = sensors.at("q_rad", srow, j);
    return link_poses(model_, pose_xyz_wxyz(p), q);
  }
  // /tf: each frame's pose in its parent from the nearest /tf message, else from /tf_static,
  // chained up to a frame that is nobody's child (the fixed frame, "world").
  const TfLog& tf = log_.tf;
  const std::size_t row = tf.nearest(t_s);
  const std::size_t n = tf.frames.size();
  std::vector<const std::array<double, 7>*> local(n, nullptr);
  for (std::size_t f = 0; f < n; ++f)
    if (tf.has_static[f]) local[f] = &tf.static_pose[f];
  for (const auto& [f, p] : tf.poses[row]) local[f] = &p;
  std::vector<Eigen::Isometry3d> world(n);
  std::vector<int> state(n, 0);  // 0 not done, 1 in progress (a cycle), 2 done
  std::function<const Eigen::Isometry3d&(std::size_t)> resolve = [&](std::size_t f) -> const Eigen::Isometry3d& {
    if (state[f] == 2) return world[f];
    if (state[f] == 1 || local[f] == nullptr) {
      world[f] = unknown_pose();
    } else {
      state[f] = 1;
      const int parent = tf.frame_index(tf.parents[f]);
      const Eigen::Isometry3d X_parent =
          parent < 0 ? Eigen::Isometry3d::Identity() : resolve(static_cast<std::size_t>(parent));
      world[f] = X_parent * pose_xyz_xyzw(*local[f]);
    }
    state[f] = 2;
    return world[f];
  };
  for (std::size_t l = 0; l < X.size(); ++l) X[l] = resolve(static_cast<std::size_t>(tf_frame_of_link_[l]));
  return X;
}

std::vector<ShapeView> robot_views(const RobotShape& shape, const std::vector<Eigen::Isometry3d>& X_WL, View view) {
  // Side: (x, z), depth y (far first: larger y is farther from a viewer at -y). Top: (x, y),
  // depth z (low first, so what is higher covers it).
  const int a = view == View::kSide ? 2 : 1, d = view == View::kSide ? 1 : 2;
  std::vector<ShapeView> out;
  for (std::size_t s = 0; s < shape.link.size(); ++s) {
    const std::size_t l = shape.link[s];
    if (l >= X_WL.size() || !std::isfinite(X_WL[l].translation().x())) continue;
    ShapeView v;
    std::vector<std::pair<double, double>> pts;
    for (const Eigen::Vector3d& q : shape.points_L[s]) {
      const Eigen::Vector3d w = X_WL[l] * q;
      pts.push_back({w.x(), w[a]});
      v.y += w[d];
    }
    v.y /= static_cast<double>(shape.points_L[s].size());
    for (const auto& h : hull(pts)) {
      v.x.push_back(h.first);
      v.z.push_back(h.second);
    }
    out.push_back(std::move(v));
  }
  if (view == View::kSide) {
    std::stable_sort(out.begin(), out.end(), [](const ShapeView& p, const ShapeView& q) { return p.y > q.y; });
  } else {
    std::stable_sort(out.begin(), out.end(), [](const ShapeView& p, const ShapeView& q) { return p.y < q.y; });
  }
  return out;
}

std::vector<ShapeView> robot_at(const RobotShape& shape, const LinkPoses& poses, double t_s) {
  return robot_views(shape, poses.at(t_s), View::kSide);
}

/// Draws the robot: near side (right, y below the waist) dark, far side light, middle between.
void draw_robot(Axes& ax, const std::vector<ShapeView>& shapes, double waist_y, int tint, bool outline_only,
                const Color& outline, bool name_it, const std::string& sfx) {
  // Two tints for alternate snapshots, apart in luminance too (66 / 113 near, 195 / 224 far).
  static const Color kNear[2] = {{55, 65, 100}, {160, 100, 60}};
  static const Color kMid[2] = {{120, 130, 160}, {200, 150, 110}};
  static const Color kFar[2] = {{190, 195, 210}, {240, 220, 200}};
  bool named_near = false, named_far = false;
  for (const ShapeView& v : shapes) {
    const int side = v.y < waist_y - 0.03 ? 0 : (v.y > waist_y + 0.03 ? 2 : 1);
    const Color fill = side == 0 ? kNear[tint] : (side == 2 ? kFar[tint] : kMid[tint]);
    std::string name;
    if (name_it && side == 0 && !named_near) {
      name = "robot, right side (near)" + sfx;
      named_near = true;
    } else if (name_it && side == 2 && !named_far) {
      name = "robot, left side (far)" + sfx;
      named_far = true;
    }
    ax.polygon(v.x, v.z, name, fill, outline_only ? 0.0 : 0.9, outline);
  }
}

}  // namespace biped::plot::scene
