// Drawing pieces shared by the walk figures (walk_figures.cpp) and the walk video
// (walk_video.cpp): the robot as the hulls of its collision shapes at given link poses, the
// terrain as a side silhouette, footprints, event looks and labels, the colours of the
// quantities. Internal to biped::plot_figures (not installed as an API); OpenCV-free.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "app/scenario.h"
#include "plot/figure.h"
#include "plot/walk_log.h"
#include "robot/robot_model.h"

namespace biped::plot::scene {

// Event kinds (controller/telemetry.h EventKind).
constexpr int kLiftOff = 0, kLanding = 1, kHorizontalContact = 2, kHorizontalRelease = 3, kEarlyLanding = 4,
              kLateLanding = 5;

/// True for the three landing kinds (planned, early, late).
inline bool is_landing(int kind) { return kind == kLanding || kind == kEarlyLanding || kind == kLateLanding; }
/// "R" / "L" for foot 0 / 1.
inline const char* foot_letter(int foot) { return foot == 0 ? "R" : "L"; }
/// "right" / "left" for foot 0 / 1.
inline const char* foot_word(int foot) { return foot == 0 ? "right" : "left"; }

/// `v` with `decimals` digits after the point ("%.*f").
std::string fmt(double v, int decimals);

// Colours of the quantities (Okabe-Ito-like, luminance spread for greyscale print).
inline constexpr Color kCog{31, 58, 147};        ///< dark blue
inline constexpr Color kZmp{213, 94, 0};         ///< vermilion
inline constexpr Color kDesired{0, 140, 100};    ///< bluish green
inline constexpr Color kTrueZmp{120, 120, 120};  ///< grey
inline constexpr Color kRightSpan{60, 100, 200};
inline constexpr Color kLeftSpan{220, 140, 30};
inline constexpr Color kTerrainFill{214, 196, 160};
inline constexpr Color kTerrainEdge{120, 100, 70};

/// A line style of colour c.
SeriesStyle style(const Color& c, LineStyle line, double width = 2.0, Marker m = Marker::kNone);
/// Markers only (no line) of colour c.
SeriesStyle marker_style(const Color& c, Marker m, double size = 11.0, double width = 2.0);

/// The terrain of a run from its scenario metadata; nullopt when the log lacks it or it does not
/// parse (with the reason in `why`).
std::optional<app::Terrain> terrain_of(const WalkLog& log, std::string* why);
/// Terrain height profile along x at lateral position y (m): x samples every 2 mm with the tile
/// edges kept sharp (two samples 1e-6 m apart at each edge).
void terrain_profile(const app::Terrain& terrain, double y, double x0, double x1, std::vector<double>& xs,
                     std::vector<double>& zs);
/// Side silhouette of the terrain: the highest point over y in [y0, y1] at each x (m).
void terrain_silhouette(const app::Terrain& terrain, double y0, double y1, double x0, double x1,
                        std::vector<double>& xs, std::vector<double>& zs);
/// Draws a terrain profile as a filled block down to z_bottom (m).
void draw_profile(Axes& ax, const std::vector<double>& xs, const std::vector<double>& zs, double z_bottom,
                  const std::string& name, double alpha = 1.0);

/// The /truth field of the sole pose of foot 0 (right) / 1 (left).
const char* pose_field(int foot);
/// Yaw (rad) of the quaternion (w, x, y, z).
double yaw_of(double w, double x, double y, double z);
/// Half length and half width of the sole, m (the URDF's sole link box; HRP-2 defaults).
std::pair<double, double> sole_half_size(const WalkLog& log);
/// A rectangle of half sizes (hl, hw) at (x, y) rotated by yaw (rad), as polygon vertices.
void footprint(double x, double y, double yaw, double hl, double hw, std::vector<double>& px, std::vector<double>& py);

/// Colour and short word of an event kind.
struct EventLook {
  Color color;       ///< marker and label colour
  const char* word;  ///< "lift", "land", "hit", "free", "early", "late"
};
/// The look of event kind `kind` (LoggedEvent::kind).
EventLook event_look(int kind);
/// "R hit x", "L land", ...
std::string event_label(const LoggedEvent& e);

/// The robot's collision geometry as sample points in each link frame.
struct RobotShape {
  std::vector<std::size_t> link;                       ///< link of each shape
  std::vector<std::vector<Eigen::Vector3d>> points_L;  ///< sample points in the link frame, m
};
/// The shapes of every link's collision geometry.
RobotShape robot_shape(const RobotModel& m);

/// One shape of the robot at one instant, projected on the view plane (convex hull).
struct ShapeView {
  double y = 0.0;          ///< mean depth: world y for the side view, world z for the top view
  std::vector<double> x;   ///< hull vertices, world x, m
  std::vector<double> z;   ///< hull vertices, world z (side view) or world y (top view), m
};

/// Which plane a view projects on.
enum class View {
  kSide,  ///< x-z, seen from -y (the robot's right side)
  kTop,   ///< x-y, seen from +z
};

/// The world pose of every link of a run (index as RobotModel::links) at any time, from the
/// first of: /truth's field link_poses (the logs before /tf carried the link poses), the
/// transforms of /tf and /tf_static chained from the fixed frame, the forward kinematics of
/// /sensors' joint angles at /truth's waist pose. Each at its sample nearest the time asked; a
/// link whose pose is unknown gets a NaN translation.
class LinkPoses {
 public:
  /// Throws MissingData naming what the log lacks for all three.
  LinkPoses(const WalkLog& log, const RobotModel& model);
  std::vector<Eigen::Isometry3d> at(double t_s) const;
  /// "/truth link_poses", "/tf" or "joint angles": where the poses come from.
  const char* source() const;

 private:
  enum class Source { kTruth, kTf, kKinematics };
  const WalkLog& log_;
  const RobotModel& model_;
  Source source_ = Source::kTf;
  std::vector<int> tf_frame_of_link_;  ///< index in log.tf.frames of each link
};
/// Every shape of the robot at link poses X_WL (index as RobotModel::links), sorted far to near
/// (side: larger y first; top: lower z first); links with a NaN translation are left out.
std::vector<ShapeView> robot_views(const RobotShape& shape, const std::vector<Eigen::Isometry3d>& X_WL, View view);
/// Side view of the robot at time t_s.
std::vector<ShapeView> robot_at(const RobotShape& shape, const LinkPoses& poses, double t_s);

/// Draws a side view of the robot: near side (right, y below waist_y - 3 cm) dark, far side
/// light, middle between; `tint` 0 or 1 (two palettes for alternate snapshots); outline_only
/// draws the hulls unfilled in `outline`; name_it names the near and far sides in the legend.
void draw_robot(Axes& ax, const std::vector<ShapeView>& shapes, double waist_y, int tint, bool outline_only,
                const Color& outline, bool name_it, const std::string& sfx);

}  // namespace biped::plot::scene
