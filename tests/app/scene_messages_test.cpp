// The 3D scene channels (/tf, /robot_description, /scene) of a real walk log, decoded by the
// reference ROS 1 readers (tests/recorder/node/read_scene.js: @mcap/core, @foxglove/rosmsg,
// @foxglove/rosmsg-serialization), and the link poses rebuilt from /tf checked against the
// kinematics of the logged joint angles.
#include "app/scene_messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/log_input.h"
#include "app/log_schema.h"
#include "app/params.h"
#include "app/walk_loop.h"
#include "recorder/mcap_reader.h"
#include "robot/urdf_loader.h"

namespace biped::app {
namespace {

std::string scratch(const std::string& name) {
  const std::string dir = std::string(BIPED_BINARY_DIR) + "/test_scratch/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(SceneSchemas, CarryEveryDependentType) {
  const std::string tf = tf_message_definition();
  for (const char* t : {"MSG: geometry_msgs/TransformStamped", "MSG: std_msgs/Header", "MSG: geometry_msgs/Transform",
                        "MSG: geometry_msgs/Vector3", "MSG: geometry_msgs/Quaternion"}) {
    EXPECT_NE(tf.find(t), std::string::npos) << t;
  }
  const std::string ma = marker_array_definition();
  for (const char* t : {"MSG: visualization_msgs/Marker", "MSG: std_msgs/Header", "MSG: geometry_msgs/Pose",
                        "MSG: geometry_msgs/Point", "MSG: geometry_msgs/Quaternion", "MSG: geometry_msgs/Vector3",
                        "MSG: std_msgs/ColorRGBA"}) {
    EXPECT_NE(ma.find(t), std::string::npos) << t;
  }
  EXPECT_EQ(string_definition(), "string data\n");
}

TEST(SceneMessages, TfHasOneTransformPerUrdfLink) {
  const RobotModel model = load_urdf_file("data/hrp2/hrp2.urdf");
  const std::vector<Eigen::Isometry3d> X = link_poses(model, Eigen::Isometry3d::Identity(), half_sitting_posture());
  Ros1Buffer b;
  encode_tf(model, X, 1'500'000'000ull, &b);
  std::uint32_t n = 0;
  std::memcpy(&n, b.bytes().data(), 4);
  EXPECT_EQ(n, model.links.size() + model.frames.size());
  EXPECT_EQ(n, 36u);  // every <link> of the URDF
  // Per transform: seq, stamp (8), frame id, child id, 7 float64.
  std::size_t expected = 4;
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const int pj = model.links[l].parent_joint;
    const std::string parent = pj < 0 ? "world" : model.links[static_cast<std::size_t>(model.joints[static_cast<std::size_t>(pj)].parent_link)].name;
    expected += 4 + 8 + 4 + parent.size() + 4 + model.links[l].name.size() + 56;
  }
  for (const Frame& f : model.frames) expected += 4 + 8 + 4 + model.links[static_cast<std::size_t>(f.link)].name.size() + 4 + f.name.size() + 56;
  EXPECT_EQ(b.bytes().size(), expected);
}

TEST(SceneMessages, LinkShapesCoverEveryCollisionGeometry) {
  const RobotModel model = load_urdf_file("data/hrp2/hrp2.urdf");
  std::size_t geometries = 0;
  for (const Link& l : model.links) geometries += l.collisions.size();
  const std::vector<Marker> m = link_shape_markers(model);
  EXPECT_GE(m.size(), geometries);
  for (const Marker& x : m) {
    EXPECT_TRUE(x.frame_locked);
    EXPECT_EQ(x.lifetime_ns, 0u);
    EXPECT_GE(model.link_index(x.frame_id), 0) << x.frame_id;
  }
}

// Every message path of the Foxglove layout names a field of this build's log (a renamed field
// would leave a panel empty without an error).
TEST(FoxgloveLayout, PathsNameLoggedFields) {
  std::ifstream in("data/foxglove/biped-layout.json");
  ASSERT_TRUE(in) << "data/foxglove/biped-layout.json";
  nlohmann::json j;
  in >> j;
  const std::map<std::string, recorder::MessageSpec> specs = {
      {Topics::kController, telemetry_spec()}, {Topics::kSensors, sensors_spec()}, {Topics::kEvents, event_spec()}};
  int checked = 0;
  bool has_3d = false;
  for (const auto& [id, panel] : j["configById"].items()) {
    if (id.rfind("3D!", 0) == 0) {
      has_3d = true;
      EXPECT_EQ(panel["followTf"], SceneTopics::kWorldFrame);
      EXPECT_TRUE(panel["topics"][SceneTopics::kScene]["visible"].get<bool>());
    }
    if (!panel.contains("paths")) continue;
    for (const auto& p : panel["paths"]) {
      const std::string v = p["value"].get<std::string>();  // /topic.field[i]
      const std::size_t dot = v.find('.'), br = v.find('[');
      ASSERT_NE(dot, std::string::npos) << v;
      const std::string topic = v.substr(0, dot), field = v.substr(dot + 1, br == std::string::npos ? std::string::npos : br - dot - 1);
      ASSERT_TRUE(specs.count(topic)) << v;
      const recorder::FieldSpec* f = nullptr;
      for (const recorder::FieldSpec& x : specs.at(topic).fields) {
        if (x.name == field) f = &x;
      }
      ASSERT_NE(f, nullptr) << v;
      if (br != std::string::npos) {
        EXPECT_LT(std::stoul(v.substr(br + 1)), f->array_len) << v;
      } else {
        EXPECT_EQ(f->array_len, 0u) << v;
      }
      ++checked;
    }
  }
  EXPECT_TRUE(has_3d);
  EXPECT_GE(checked, 10);
}

// Angle of the rotation between two orientations, rad.
double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2.0 * std::asin(std::min(1.0, (a.conjugate() * b).vec().norm()));
}

TEST(SceneLog, ReferenceReadersDecodeEveryMessageAndTfMatchesTheKinematics) {
  // paper_2cm up to after the right foot's second swing has hit the block: terrain, landings
  // and horizontal-contact events in 5 s.
  std::vector<SetArg> sets = {parse_set_argument("duration_s=5")};
  const Scenario scenario = load_scenario("data/scenarios/paper_2cm.yaml", sets);
  const ParamSet params = load_params_for(scenario);
  const RobotModel model = load_urdf_file(scenario.robot.urdf_path);
  const std::string dir = scratch("scene_log");
  WalkOptions opt;
  opt.log_path = dir + "/walk.mcap";
  const WalkSummary s = run_walk(scenario, params, model, opt);
  ASSERT_FALSE(s.fell);

  const std::string json_path = dir + "/scene.json";
  const std::string cmd = "node '" + std::string(BIPED_SOURCE_DIR) + "/tests/recorder/node/read_scene.js' '" +
                          opt.log_path + "' > '" + json_path + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "the reference readers failed on " << opt.log_path
                                          << " (npm ci --prefix tests/recorder/node?)";
  nlohmann::json j;
  {
    std::ifstream in(json_path);
    in >> j;
  }

  recorder::McapReader reader;
  reader.open(opt.log_path);
  std::map<std::string, std::uint64_t> counts;
  std::map<std::uint16_t, std::string> topic_of;
  for (const auto& [id, c] : reader.channels()) topic_of[id] = c.topic;
  // Every message of every channel decoded by the reference readers.
  reader.read_messages([&](const recorder::MessageView& m) { ++counts[topic_of[m.channel_id]]; });
  for (const auto& [topic, n] : counts) {
    ASSERT_TRUE(j["channels"].contains(topic)) << topic;
    EXPECT_EQ(j["channels"][topic]["decoded"].get<std::uint64_t>(), n) << topic;
  }
  EXPECT_EQ(j["channels"]["/tf"]["schema_name"], "tf2_msgs/TFMessage");
  EXPECT_EQ(j["channels"]["/scene"]["schema_name"], "visualization_msgs/MarkerArray");
  EXPECT_EQ(j["channels"]["/robot_description"]["schema_name"], "std_msgs/String");
  EXPECT_EQ(counts["/tf"], s.ticks);  // the control rate
  EXPECT_EQ(counts["/robot_description"], 1u);
  EXPECT_EQ(j["robot_description"].get<std::string>(), model.urdf_xml);

  // /scene: what the 3D view shows, in frames /tf defines.
  const nlohmann::json& sc = j["scene"];
  EXPECT_TRUE(sc["constants_ok"].get<bool>());
  EXPECT_TRUE(sc["unknown_frames"].empty()) << sc["unknown_frames"].dump();
  for (const char* ns : {"robot", "terrain", "footprints_planned", "footprints_actual", "cog_reference",
                         "cog_measured", "zmp_reference", "zmp_measured", "cog_reference_path", "zmp_measured_path",
                         "support_polygon", "contact_events", "contact_event_labels"}) {
    EXPECT_TRUE(sc["namespaces"].contains(ns)) << ns;
  }
  bool horizontal_label = false;
  for (const auto& l : sc["labels"]) horizontal_label = horizontal_label || l.get<std::string>().find("right horizontal_contact x") == 0;
  EXPECT_TRUE(horizontal_label) << sc["labels"].dump();
  // About 20 Hz plus the events: far fewer than the control ticks.
  EXPECT_LT(counts["/scene"], s.ticks / 8);

  // /tf frames: every URDF link, chained to "world" through the waist.
  const nlohmann::json& tf = j["tf"];
  std::vector<std::string> frames = tf["frames"].get<std::vector<std::string>>();
  ASSERT_EQ(frames.size(), model.links.size() + model.frames.size());
  EXPECT_EQ(frames[0], model.links[0].name);
  EXPECT_EQ(tf["parents"][0], "world");

  // The logged joint angles (/sensors, encoders) and the truth (/truth) at each tick.
  const InChannel in_s = open_channel(reader, opt.log_path, Topics::kSensors, nullptr, true);
  const recorder::MessageSpec tspec = truth_spec(model.links.size());
  const InChannel in_t = open_channel(reader, opt.log_path, Topics::kTruth, &tspec, true);
  std::map<std::uint64_t, SensorFrame> sensors;
  std::map<std::uint64_t, TruthRecord> truth;
  reader.read_messages([&](const recorder::MessageView& m) {
    if (m.channel_id == in_s.id) {
      decode_message_into(in_s, m, visit_sensors, opt.log_path, sensors[m.log_time_ns]);
    } else if (m.channel_id == in_t.id) {
      TruthRecord& r = truth[m.log_time_ns];
      r.link_poses.assign(7 * model.links.size(), 0.0);
      decode_message_into(in_t, m, visit_truth, opt.log_path, r);
    }
  });

  double max_truth_dp = 0, max_truth_da = 0;   // /tf rebuilt against /truth's link poses
  double max_fk_dp = 0, max_fk_da = 0;         // /tf rebuilt against FK of the encoder angles
  std::string worst_link;
  const std::size_t n_ticks = tf["poses"].size();
  ASSERT_EQ(n_ticks, s.ticks);
  for (std::size_t k = 0; k < n_ticks; ++k) {
    const std::uint64_t t_ns = tf["stamps"][k].get<std::uint64_t>();
    ASSERT_EQ(t_ns, k * 5'000'000ull);
    ASSERT_TRUE(sensors.count(t_ns) && truth.count(t_ns)) << t_ns;
    const TruthRecord& tr = truth[t_ns];
    const auto& w = tr.waist_position_m;
    const auto& qw = tr.waist_orientation_wxyz;
    const Eigen::Isometry3d X_WB = Eigen::Translation3d(w[0], w[1], w[2]) * Eigen::Quaterniond(qw[0], qw[1], qw[2], qw[3]);
    const std::vector<Eigen::Isometry3d> fk = link_poses(model, X_WB, sensors[t_ns].q_rad);
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const auto& p = tf["poses"][k][f];
      const Eigen::Vector3d pos(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
      const Eigen::Quaterniond q(p[6].get<double>(), p[3].get<double>(), p[4].get<double>(), p[5].get<double>());
      Eigen::Isometry3d X_fk;
      if (f < model.links.size()) {
        const double* lp = &tr.link_poses[7 * f];
        max_truth_dp = std::max(max_truth_dp, (pos - Eigen::Vector3d(lp[0], lp[1], lp[2])).norm());
        max_truth_da = std::max(max_truth_da, angle_between(q, Eigen::Quaterniond(lp[3], lp[4], lp[5], lp[6])));
        X_fk = fk[f];
      } else {
        const Frame& fr = model.frames[f - model.links.size()];
        X_fk = fk[static_cast<std::size_t>(fr.link)] * fr.X_LF;
      }
      const double dp = (pos - X_fk.translation()).norm();
      if (dp > max_fk_dp) worst_link = frames[f];
      max_fk_dp = std::max(max_fk_dp, dp);
      max_fk_da = std::max(max_fk_da, angle_between(q, Eigen::Quaterniond(X_fk.rotation())));
    }
  }
  std::printf("tf vs truth: %.3g m, %.3g rad; tf vs FK(encoders): %.3g m (%s), %.3g deg\n", max_truth_dp, max_truth_da,
              max_fk_dp, worst_link.c_str(), max_fk_da * 180.0 / M_PI);
  // /tf chains the truth's own poses: equal up to the rounding of the relative transforms.
  EXPECT_LT(max_truth_dp, 1e-9);
  EXPECT_LT(max_truth_da, 1e-9);
  // Against the kinematics of the encoder angles from the truth waist pose, the difference is the
  // simulator's joint constraint error summed along each chain (ODE joints are soft, and the
  // contacts pull on the feet; the encoders read the joints' own angles). Measured on this walk,
  // the collision included: 0.016 mm (at an ankle) and 0.0016 deg; bounds about six times that.
  EXPECT_LT(max_fk_dp, 1.0e-4);
  EXPECT_LT(max_fk_da * 180.0 / M_PI, 0.01);
}

}  // namespace
}  // namespace biped::app
