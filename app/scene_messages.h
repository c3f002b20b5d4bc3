// The 3D scene of a walk log in the standard ROS 1 messages that Foxglove's 3D panel and RViz
// read: /tf and /tf_static (tf2_msgs/TFMessage: every link and frame of the simulated robot; the
// transforms that never change once on /tf_static), /robot_description (std_msgs/String, the
// URDF) and the visualization_msgs/MarkerArray topics /scene/static (link shapes, terrain: once),
// /scene/footprints (the planned and actual footprints shown: all again whenever they change) and /scene
// (COG / ZMP and their paths, the support polygon, contact events). A viewer that seeks is given
// the latest message of each topic, so every topic but /scene carries a complete state in each
// message. The schemas are the full ROS 1 definitions with their dependencies (the `MSG:`
// sections of a bag's message_definition), so that any ROS 1 reader decodes them; the biped
// tools read the flat biped/* channels, and the plots /tf for the link poses.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "controller/telemetry.h"
#include "controller/walking_controller.h"
#include "robot/robot_model.h"
#include "robot/terrain.h"

namespace biped::app {

/// Topics and schema names of the scene channels.
struct SceneTopics {
  static constexpr const char* kTf = "/tf";
  static constexpr const char* kTfStatic = "/tf_static";
  static constexpr const char* kRobotDescription = "/robot_description";
  static constexpr const char* kScene = "/scene";
  static constexpr const char* kSceneFootprints = "/scene/footprints";
  static constexpr const char* kSceneStatic = "/scene/static";
  static constexpr const char* kTfSchema = "tf2_msgs/TFMessage";
  static constexpr const char* kStringSchema = "std_msgs/String";
  static constexpr const char* kMarkerArraySchema = "visualization_msgs/MarkerArray";
  /// The fixed frame every transform chain starts from.
  static constexpr const char* kWorldFrame = "world";
};

/// The ros1msg schema texts (ROS Noetic definitions, dependencies after "MSG:" separators).
const std::string& tf_message_definition();
const std::string& string_definition();
const std::string& marker_array_definition();

/// A ROS 1 serializer (little-endian; string = uint32 length + bytes; time = uint32 sec, nsec;
/// variable arrays = uint32 count + elements) into a reusable buffer.
class Ros1Buffer {
 public:
  void clear() { bytes_.clear(); }
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void i32(std::int32_t v) { put(&v, 4); }
  void u32(std::uint32_t v) { put(&v, 4); }
  void f32(float v) { put(&v, 4); }
  void f64(double v) { put(&v, 8); }
  void str(const std::string& s);
  /// ROS time or duration from nanoseconds (sec, nsec).
  void time_ns(std::uint64_t ns);
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void put(const void* p, std::size_t n);
  std::vector<std::uint8_t> bytes_;
};

/// The /tf transforms of one instant: world -> root link (the waist) and parent link -> child
/// link for every link that moves against its parent (`rigid_to_parent[l]` false; the vector
/// has one entry per link, the root's ignored). `X_W_links` is every link's world pose
/// (RobotModel::links order, e.g. the simulator's truth). Frame ids are the URDF link names.
/// Encodes a tf2_msgs/TFMessage stamped `t_ns`.
void encode_tf(const RobotModel& model, const std::vector<Eigen::Isometry3d>& X_W_links,
               const std::vector<bool>& rigid_to_parent, std::uint64_t t_ns, Ros1Buffer* out);

/// The /tf_static transforms, which never change: parent link -> child link for every link
/// rigid to its parent, at `X_W_links` (any instant, e.g. the first), and link -> frame for the
/// model's fixed frames (IMU, ankle sensors, soles). With encode_tf's transforms of the same
/// `rigid_to_parent`, every link and frame of the model chains to "world".
void encode_tf_static(const RobotModel& model, const std::vector<Eigen::Isometry3d>& X_W_links,
                      const std::vector<bool>& rigid_to_parent, std::uint64_t t_ns, Ros1Buffer* out);

/// Encodes a std_msgs/String.
void encode_string(const std::string& text, Ros1Buffer* out);

/// visualization_msgs/Marker, the fields this log uses (header seq 0, stamp = the message's).
struct Marker {
  enum Type : std::int32_t { kArrow = 0, kCube = 1, kSphere = 2, kCylinder = 3, kLineStrip = 4, kLineList = 5,
                             kSphereList = 7, kTextViewFacing = 9, kTriangleList = 11 };
  enum Action : std::int32_t { kAdd = 0, kDelete = 2, kDeleteAll = 3 };
  std::string frame_id = SceneTopics::kWorldFrame;
  std::string ns;
  std::int32_t id = 0;
  std::int32_t type = kCube;
  std::int32_t action = kAdd;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< in frame_id
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();          ///< m (ROS meaning per type)
  std::array<float, 4> rgba{1.0f, 1.0f, 1.0f, 1.0f};
  std::uint64_t lifetime_ns = 0;  ///< 0 = until replaced or deleted
  bool frame_locked = false;
  std::vector<Eigen::Vector3d> points;  ///< m, in frame_id (line strips, lists, triangles)
  std::string text;
};

/// Encodes a visualization_msgs/MarkerArray stamped `t_ns`.
void encode_marker_array(const std::vector<Marker>& markers, std::uint64_t t_ns, Ros1Buffer* out);

/// The robot's collision shapes as markers in their link frames (namespace "robot", frame
/// locked, lifetime 0): what shows the robot in a viewer without a URDF layer.
std::vector<Marker> link_shape_markers(const RobotModel& model);

/// The terrain tiles as one triangle list (namespace "terrain"): top triangles as the simulator
/// splits them, and the four sides down to the floor.
std::vector<Marker> terrain_markers(const std::vector<TerrainTile>& tiles);

/// Rates and lengths of the scene markers.
struct SceneParams {
  std::uint64_t dynamic_period_ns = 50'000'000;    ///< COG / ZMP markers and path pieces: 20 Hz
  std::uint64_t path_length_ns = 2'000'000'000;    ///< the recent path shown
  std::uint64_t event_lifetime_ns = 3'000'000'000; ///< how long a contact-event label stays
  std::array<double, 2> sole_size_m{0.2172, 0.138};  ///< footprint rectangle (x, y)
  /// Planned footprints shown: the two the robot stands on or last stood on and this many
  /// after them (a long walk's whole plan would make each message as long as the walk).
  std::size_t footprints_ahead = 8;
  std::size_t landings_shown = 10;  ///< actual footprints shown: the latest landings
};

/// Builds the scene marker messages of a walk, tick by tick: /scene/static once, /scene/footprints
/// whenever the footprints change, /scene every dynamic_period and at each contact event. Reads
/// nothing but its arguments.
class SceneRecorder {
 public:
  SceneRecorder(const RobotModel& model, std::vector<TerrainTile> tiles, const SceneParams& params);

  /// Which messages a step filled (each a MarkerArray stamped with the step's time).
  struct Due {
    bool static_markers = false;  ///< static_message(): link shapes and terrain (the first step only)
    bool footprints = false;      ///< footprints_message(): every planned and actual footprint
    bool scene = false;           ///< scene_message(): COG, ZMP, path pieces, support polygon, events
  };

  /// Called once per control tick with what the controller and the simulator report at that
  /// tick. /scene is due every dynamic_period and at each contact event (its label); its paths
  /// are drawn piece by piece, one line segment per quantity and period whose id cycles through
  /// path_length / dynamic_period + 1 values, so that each piece replaces the one a path length
  /// older. /scene/footprints is due at the first step, at each landing (the truth sole pose at
  /// its detection) and when the footprints shown change; each message deletes the footprints
  /// shown before and adds those shown now. `steps_completed` counts the landings so far (the
  /// planned footprints start with the two of the initial stance).
  Due step(std::uint64_t t_ns, const controller::Telemetry& tel, const controller::Event* events, int event_count,
           const std::vector<controller::Footprint>& planned, const std::array<Eigen::Isometry3d, 2>& X_W_sole);
  /// The planned footprints shown when `steps_completed` landings are done: [first, last).
  std::pair<std::size_t, std::size_t> planned_window(std::size_t planned_count, std::size_t steps_completed) const;

  const std::vector<std::uint8_t>& static_message() const { return static_out_.bytes(); }
  const std::vector<std::uint8_t>& footprints_message() const { return footprints_out_.bytes(); }
  const std::vector<std::uint8_t>& scene_message() const { return scene_out_.bytes(); }

 private:
  void add_dynamic(const controller::Telemetry& tel);
  void add_footprints(const std::vector<controller::Footprint>& planned, std::pair<std::size_t, std::size_t> window);
  double ground_z(double x, double y) const;

  SceneParams params_;
  std::vector<TerrainTile> tiles_;
  std::vector<Marker> static_markers_;        ///< link shapes and terrain
  std::vector<Marker> actual_footprints_;     ///< one per detected landing, truth sole pose
  /// Ref COG, measured COG, ref ZMP, measured ZMP at the last dynamic period.
  std::array<Eigen::Vector3d, 4> last_sample_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                              Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::uint64_t samples_ = 0;                 ///< dynamic periods so far
  bool started_ = false;
  std::uint64_t next_dynamic_ns_ = 0;
  std::int32_t event_id_ = 0;
  std::vector<controller::Footprint> planned_sent_;  ///< the planned footprints last sent
  std::pair<std::size_t, std::size_t> window_sent_{0, 0};  ///< their indices
  std::vector<Marker> markers_;  ///< the message being built (reused)
  Ros1Buffer static_out_, footprints_out_, scene_out_;
};

}  // namespace biped::app
