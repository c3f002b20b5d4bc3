// The 3D scene channels (/tf, /tf_static, /robot_description, /scene, /scene/footprints,
// /scene/static) of a real walk log, decoded by the reference ROS 1 readers
// (tests/recorder/node/read_scene.js: @mcap/core, @foxglove/rosmsg,
// @foxglove/rosmsg-serialization), and the link poses rebuilt from /tf checked against the
// truth and the kinematics of the logged joint angles; the recorder's own /tf reader against the
// encoder.
#include "app/scene_messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/log_input.h"
#include "app/log_schema.h"
#include "app/params.h"
#include "app/walk_loop.h"
#include "recorder/mcap_reader.h"
#include "recorder/ros1_tf.h"
#include "base/input_error.h"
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

// The links the locked upper body fuses with their parent (chest and below: what the simulator
// reports as rigid).
std::vector<bool> locked_upper_body(const RobotModel& model) {
  std::vector<bool> rigid(model.links.size(), false);
  for (std::size_t l = 1; l < model.links.size(); ++l) {
    const int actuated = model.joints[static_cast<std::size_t>(model.links[l].parent_joint)].actuated_index;
    rigid[l] = actuated >= JointIndex::kChest;
  }
  return rigid;
}

TEST(SceneMessages, TfAndTfStaticHoldOneTransformPerUrdfLink) {
  const RobotModel model = load_urdf_file("data/hrp2/hrp2.urdf");
  const std::vector<Eigen::Isometry3d> X = link_poses(model, Eigen::Isometry3d::Identity(), half_sitting_posture());
  for (const std::vector<bool>& rigid : {std::vector<bool>(model.links.size(), false), locked_upper_body(model)}) {
    std::size_t n_rigid = 0;
    for (bool r : rigid) n_rigid += r;
    Ros1Buffer b, st;
    encode_tf(model, X, rigid, 1'500'000'000ull, &b);
    encode_tf_static(model, X, rigid, 0, &st);
    std::uint32_t n = 0, n_static = 0;
    std::memcpy(&n, b.bytes().data(), 4);
    std::memcpy(&n_static, st.bytes().data(), 4);
    EXPECT_EQ(n, model.links.size() - n_rigid);
    EXPECT_EQ(n_static, n_rigid + model.frames.size());
    EXPECT_EQ(n + n_static, 36u);  // every <link> of the URDF
    // Per transform: seq, stamp (8), frame id, child id, 7 float64.
    std::size_t expected = 4, expected_static = 4;
    for (std::size_t l = 0; l < model.links.size(); ++l) {
      const int pj = model.links[l].parent_joint;
      const std::string parent = pj < 0 ? "world" : model.links[static_cast<std::size_t>(model.joints[static_cast<std::size_t>(pj)].parent_link)].name;
      (rigid[l] ? expected_static : expected) += 4 + 8 + 4 + parent.size() + 4 + model.links[l].name.size() + 56;
    }
    for (const Frame& f : model.frames) expected_static += 4 + 8 + 4 + model.links[static_cast<std::size_t>(f.link)].name.size() + 4 + f.name.size() + 56;
    EXPECT_EQ(b.bytes().size(), expected);
    EXPECT_EQ(st.bytes().size(), expected_static);
  }
}

// The recorder's /tf reader (what the plots use) decodes what the encoder wrote: chained from
// "world", /tf and /tf_static give back every link's pose.
TEST(SceneMessages, RecorderTfReaderRebuildsTheLinkPoses) {
  const RobotModel model = load_urdf_file("data/hrp2/hrp2.urdf");
  Eigen::Isometry3d X_WB = Eigen::Translation3d(0.3, -0.1, 0.62) * Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.1, 0.3, 1.0).normalized());
  std::array<double, kNumJoints> q = half_sitting_posture();
  for (std::size_t j = 0; j < q.size(); ++j) q[j] += 0.01 * static_cast<double>(j % 7);
  const std::vector<Eigen::Isometry3d> X = link_poses(model, X_WB, q);
  const std::vector<bool> rigid = locked_upper_body(model);
  Ros1Buffer b, st;
  encode_tf(model, X, rigid, 2'005'000'000ull, &b);
  encode_tf_static(model, X, rigid, 0, &st);
  std::map<std::string, recorder::TfTransform> by_child;
  for (const auto* bytes : {&st.bytes(), &b.bytes()}) {
    for (const recorder::TfTransform& t : recorder::decode_tf_message(bytes->data(), bytes->size())) by_child[t.child] = t;
  }
  EXPECT_EQ(by_child.size(), 36u);
  EXPECT_EQ(by_child[model.links[1].name].stamp_ns, rigid[1] ? 0u : 2'005'000'000ull);
  std::function<Eigen::Isometry3d(const std::string&)> world = [&](const std::string& f) -> Eigen::Isometry3d {
    if (f == SceneTopics::kWorldFrame) return Eigen::Isometry3d::Identity();
    const recorder::TfTransform& t = by_child.at(f);
    const auto& r = t.rotation_xyzw;
    return world(t.parent) * Eigen::Translation3d(t.translation_m[0], t.translation_m[1], t.translation_m[2]) *
           Eigen::Quaterniond(r[3], r[0], r[1], r[2]);
  };
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const Eigen::Isometry3d Y = world(model.links[l].name);
    EXPECT_LT((Y.matrix() - X[l].matrix()).cwiseAbs().maxCoeff(), 1e-12) << model.links[l].name;
  }
  const Frame& sole = model.frame(FrameNames::kRightSole);
  EXPECT_LT((world(sole.name).matrix() - (X[static_cast<std::size_t>(sole.link)] * sole.X_LF).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  // Damaged bytes are named, not read past.
  std::vector<std::uint8_t> cut(b.bytes().begin(), b.bytes().end() - 3);
  EXPECT_THROW(recorder::decode_tf_message(cut.data(), cut.size()), InputError);
  std::vector<std::uint8_t> longer = b.bytes();
  longer.push_back(0);
  EXPECT_THROW(recorder::decode_tf_message(longer.data(), longer.size()), InputError);
  std::vector<std::uint8_t> huge = b.bytes();
  huge[3] = 0x7f;  // a transform count far beyond the bytes
  EXPECT_THROW(recorder::decode_tf_message(huge.data(), huge.size()), InputError);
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

// The footprints shown: the two of the current stance and footprints_ahead more, never past the plan.
TEST(SceneMessages, FootprintWindowFollowsTheSteps) {
  const RobotModel model = load_urdf_file("data/hrp2/hrp2.urdf");
  SceneParams p;
  p.footprints_ahead = 8;
  const SceneRecorder r(model, {}, p);
  using W = std::pair<std::size_t, std::size_t>;
  EXPECT_EQ(r.planned_window(30, 0), W(0, 10));
  EXPECT_EQ(r.planned_window(30, 5), W(5, 15));
  EXPECT_EQ(r.planned_window(30, 25), W(25, 30));
  EXPECT_EQ(r.planned_window(3, 5), W(3, 3));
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
      for (const char* t : {SceneTopics::kScene, SceneTopics::kSceneFootprints, SceneTopics::kSceneStatic,
                            SceneTopics::kTf, SceneTopics::kTfStatic}) {
        EXPECT_TRUE(panel["topics"][t]["visible"].get<bool>()) << t;
      }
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
  EXPECT_EQ(j["channels"]["/tf_static"]["schema_name"], "tf2_msgs/TFMessage");
  for (const char* t : {SceneTopics::kScene, SceneTopics::kSceneFootprints, SceneTopics::kSceneStatic}) {
    EXPECT_EQ(j["channels"][t]["schema_name"], "visualization_msgs/MarkerArray") << t;
  }
  EXPECT_EQ(j["channels"]["/robot_description"]["schema_name"], "std_msgs/String");
  // /tf with /truth every truth_period_ticks from tick 0; the fixed transforms once.
  const std::uint64_t period = static_cast<std::uint64_t>(opt.truth_period_ticks);
  EXPECT_EQ(period, 4u);
  EXPECT_EQ(counts["/tf"], (s.ticks + period - 1) / period);
  EXPECT_EQ(counts["/truth"], counts["/tf"]);
  EXPECT_EQ(counts["/tf_static"], 1u);
  EXPECT_EQ(counts["/robot_description"], 1u);
  EXPECT_EQ(j["robot_description"].get<std::string>(), model.urdf_xml);

  // The markers: what the 3D view shows, in frames /tf and /tf_static define.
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
  // /scene about 20 Hz plus the events: far fewer than the control ticks. The link shapes and
  // the terrain once; the footprints at the start, at the landings and when the plan changes.
  EXPECT_LT(counts["/scene"], s.ticks / 8);
  EXPECT_EQ(counts["/scene/static"], 1u);
  std::size_t landings = 0;
  for (const controller::Event& e : s.events) landings += e.kind == static_cast<int>(controller::EventKind::kLanding);
  EXPECT_GT(counts["/scene/footprints"], landings);
  EXPECT_LT(counts["/scene/footprints"], s.ticks / 8);

  // /tf frames: every URDF link and frame, chained to "world" through the waist; on /tf only
  // the waist and the links that move against their parent (the legs: the upper body is locked).
  const nlohmann::json& tf = j["tf"];
  std::vector<std::string> frames = tf["frames"].get<std::vector<std::string>>();
  ASSERT_EQ(frames.size(), model.links.size() + model.frames.size());
  EXPECT_EQ(frames[0], model.links[0].name);
  EXPECT_EQ(tf["parents"][0], "world");
  EXPECT_EQ(tf["static_frames"].size(), model.frames.size() + (kNumJoints - JointIndex::kChest));
  std::map<std::string, std::size_t> frame_index;
  for (std::size_t f = 0; f < frames.size(); ++f) frame_index[frames[f]] = f;

  // The logged joint angles (/sensors, encoders) and the truth (/truth) at each /tf stamp.
  const InChannel in_s = open_channel(reader, opt.log_path, Topics::kSensors, nullptr, true);
  const recorder::MessageSpec tspec = truth_spec();
  const InChannel in_t = open_channel(reader, opt.log_path, Topics::kTruth, &tspec, true);
  std::map<std::uint64_t, SensorFrame> sensors;
  std::map<std::uint64_t, TruthRecord> truth;
  reader.read_messages([&](const recorder::MessageView& m) {
    if (m.channel_id == in_s.id) {
      decode_message_into(in_s, m, visit_sensors, opt.log_path, sensors[m.log_time_ns]);
    } else if (m.channel_id == in_t.id) {
      decode_message_into(in_t, m, visit_truth, opt.log_path, truth[m.log_time_ns]);
    }
  });

  double max_truth_dp = 0, max_truth_da = 0;   // /tf rebuilt against /truth's waist and sole poses
  double max_fk_dp = 0, max_fk_da = 0;         // /tf rebuilt against FK of the encoder angles
  std::string worst_link;
  const std::size_t n_stamps = tf["poses"].size();
  ASSERT_EQ(n_stamps, counts["/tf"]);
  auto tf_pose = [&](std::size_t k, std::size_t f) {
    const auto& p = tf["poses"][k][f];
    return std::make_pair(Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()),
                          Eigen::Quaterniond(p[6].get<double>(), p[3].get<double>(), p[4].get<double>(), p[5].get<double>()));
  };
  auto truth_check = [&](const std::pair<Eigen::Vector3d, Eigen::Quaterniond>& a, const double* p, const double* q_wxyz) {
    max_truth_dp = std::max(max_truth_dp, (a.first - Eigen::Vector3d(p[0], p[1], p[2])).norm());
    max_truth_da = std::max(max_truth_da, angle_between(a.second, Eigen::Quaterniond(q_wxyz[0], q_wxyz[1], q_wxyz[2], q_wxyz[3])));
  };
  for (std::size_t k = 0; k < n_stamps; ++k) {
    const std::uint64_t t_ns = tf["stamps"][k].get<std::uint64_t>();
    ASSERT_EQ(t_ns, k * period * 5'000'000ull);
    ASSERT_TRUE(sensors.count(t_ns) && truth.count(t_ns)) << t_ns;
    const TruthRecord& tr = truth[t_ns];
    const auto& w = tr.waist_position_m;
    const auto& qw = tr.waist_orientation_wxyz;
    truth_check(tf_pose(k, 0), w.data(), qw.data());
    for (const auto* sole : {&tr.right_sole_pose, &tr.left_sole_pose}) {
      const char* name = sole == &tr.right_sole_pose ? FrameNames::kRightSole : FrameNames::kLeftSole;
      truth_check(tf_pose(k, frame_index.at(name)), sole->data(), sole->data() + 3);
    }
    const Eigen::Isometry3d X_WB = Eigen::Translation3d(w[0], w[1], w[2]) * Eigen::Quaterniond(qw[0], qw[1], qw[2], qw[3]);
    const std::vector<Eigen::Isometry3d> fk = link_poses(model, X_WB, sensors[t_ns].q_rad);
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const auto [pos, q] = tf_pose(k, f);
      Eigen::Isometry3d X_fk;
      const int link = model.link_index(frames[f]);
      if (link >= 0) {
        X_fk = fk[static_cast<std::size_t>(link)];
      } else {
        const Frame& fr = model.frame(frames[f]);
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
  // /tf chains the truth's own poses (the waist's, and through the feet the soles'): equal up to
  // the rounding of the relative transforms.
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
