// Tests of robot/urdf_loader.cpp with the project's HRP-2-like model (data/hrp2/hrp2.urdf) and
// with broken copies of it.
#include "robot/urdf_loader.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "base/input_error.h"

namespace biped {
namespace {

const std::string kUrdfPath = std::string(BIPED_SOURCE_DIR) + "/data/hrp2/hrp2.urdf";
const std::string kScriptPath = std::string(BIPED_SOURCE_DIR) + "/data/hrp2/make_hrp2_urdf.py";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Writes `text` to a file in this build's binary folder (so that parallel builds do not clash).
std::string write_temp(const std::string& tag, const std::string& text) {
  const std::string path = std::string(BIPED_BINARY_DIR) + "/urdf_loader_test_" + tag + ".urdf";
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

const RobotModel& hrp2() {
  static const RobotModel model = load_urdf_file(kUrdfPath);
  return model;
}

const Joint& joint(const std::string& name) {
  for (const Joint& j : hrp2().joints) {
    if (j.name == name) return j;
  }
  ADD_FAILURE() << "no joint " << name;
  static const Joint none;
  return none;
}

const Link& child_of(const std::string& joint_name) {
  return hrp2().links[static_cast<std::size_t>(joint(joint_name).child_link)];
}

bool command_exists(const std::string& cmd) {
  return std::system(("command -v " + cmd + " > /dev/null 2>&1").c_str()) == 0;
}

TEST(Hrp2Urdf, HasTheThirtyJointsInOrderWithTheirAxes) {
  const RobotModel& m = hrp2();
  // Expected axis per kJointNames entry: x roll, y pitch, z yaw.
  const char* axes = "zxyyyx" "zxyyyx" "zy" "zy" "yxzyzyy" "yxzyzyy";
  ASSERT_EQ(std::string(axes).size(), static_cast<std::size_t>(kNumJoints));
  int revolute = 0;
  for (const Joint& j : m.joints) revolute += j.type == Joint::Type::kRevolute ? 1 : 0;
  EXPECT_EQ(revolute, kNumJoints);
  for (int a = 0; a < kNumJoints; ++a) {
    const Joint& j = m.joints[static_cast<std::size_t>(m.joint_of_actuated[static_cast<std::size_t>(a)])];
    EXPECT_EQ(j.name, kJointNames[static_cast<std::size_t>(a)]);
    EXPECT_EQ(j.actuated_index, a);
    EXPECT_EQ(j.type, Joint::Type::kRevolute);
    const int k = axes[a] - 'x';
    EXPECT_TRUE(j.axis.isApprox(Eigen::Vector3d::Unit(k))) << j.name << " axis " << j.axis.transpose();
    // Every joint frame is parallel to its parent's, hence to the waist's at zero angles.
    EXPECT_TRUE(j.X_PJ.linear().isIdentity(1e-12)) << j.name;
  }
}

TEST(Hrp2Urdf, IsRootedAtTheFreeFloatingWaist) {
  const RobotModel& m = hrp2();
  ASSERT_FALSE(m.links.empty());
  EXPECT_EQ(m.links[0].name, "WAIST");
  EXPECT_EQ(m.links[0].parent_joint, -1);
  for (std::size_t i = 1; i < m.links.size(); ++i) {
    ASSERT_GE(m.links[i].parent_joint, 0) << m.links[i].name;
    const Joint& pj = m.joints[static_cast<std::size_t>(m.links[i].parent_joint)];
    EXPECT_EQ(pj.child_link, static_cast<int>(i));
    EXPECT_LT(pj.parent_link, static_cast<int>(i)) << "parents come before children";
  }
  // 1 waist + 30 actuated links, nothing else (the frames are folded away).
  EXPECT_EQ(m.links.size(), static_cast<std::size_t>(kNumJoints + 1));
  EXPECT_EQ(m.joints.size(), static_cast<std::size_t>(kNumJoints));
}

TEST(Hrp2Urdf, MassesFollowThePublishedListing) {
  const RobotModel& m = hrp2();
  EXPECT_GE(m.total_mass_kg(), 56.0);
  EXPECT_LE(m.total_mass_kg(), 60.0);
  EXPECT_DOUBLE_EQ(m.links[static_cast<std::size_t>(m.link_index("WAIST"))].mass_kg, 15.03);
  const double leg[6] = {1.235, 0.806, 2.076, 1.748, 0.654, 1.639};
  const double arm[7] = {0.810, 1.034, 1.599, 0.777, 0.555, 0.574, 0.080 + 0.49};
  const double chest_head[4] = {0.786, 11.52, 0.375, 0.993};
  double sum = 15.03;
  for (int i = 0; i < 6; ++i) {
    for (int base : {JointIndex::kRightLeg, JointIndex::kLeftLeg}) {
      EXPECT_NEAR(child_of(kJointNames[static_cast<std::size_t>(base + i)]).mass_kg, leg[i], 1e-12);
      sum += leg[i];
    }
  }
  for (int i = 0; i < 7; ++i) {
    for (int base : {JointIndex::kRightArm, JointIndex::kLeftArm}) {
      EXPECT_NEAR(child_of(kJointNames[static_cast<std::size_t>(base + i)]).mass_kg, arm[i], 1e-12);
      sum += arm[i];
    }
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(child_of(kJointNames[static_cast<std::size_t>(JointIndex::kChest + i)]).mass_kg, chest_head[i],
                1e-12);
    sum += chest_head[i];
  }
  EXPECT_NEAR(m.total_mass_kg(), sum, 1e-9);
}

TEST(Hrp2Urdf, LegGeometryMatchesThePublishedLengths) {
  for (const char* side : {"R_", "L_"}) {
    const std::string s = side;
    const double sign = s == "R_" ? -1.0 : 1.0;
    const Joint& hip_y = joint(s + "HIP_Y");
    EXPECT_EQ(hip_y.parent_link, 0) << "the hip hangs from the waist";
    EXPECT_TRUE(hip_y.X_PJ.translation().isApprox(Eigen::Vector3d(0.0, sign * 0.06, 0.0)));
    EXPECT_TRUE(joint(s + "HIP_R").X_PJ.translation().isApprox(Eigen::Vector3d(0.0, sign * 0.035, 0.0)));
    EXPECT_LT(joint(s + "HIP_P").X_PJ.translation().norm(), 1e-12);
    // Thigh and shank from the joint origins.
    EXPECT_NEAR(joint(s + "KNEE").X_PJ.translation().norm(), 0.30, 1e-12);
    EXPECT_NEAR(joint(s + "KNEE").X_PJ.translation().z(), -0.30, 1e-12);
    EXPECT_NEAR(joint(s + "ANKLE_P").X_PJ.translation().norm(), 0.30, 1e-12);
    EXPECT_NEAR(joint(s + "ANKLE_P").X_PJ.translation().z(), -0.30, 1e-12);
    EXPECT_LT(joint(s + "ANKLE_R").X_PJ.translation().norm(), 1e-12);
  }
  // Upper arm and forearm, shoulder to elbow and elbow to wrist pitch.
  for (const char* side : {"R_", "L_"}) {
    const std::string s = side;
    EXPECT_NEAR(joint(s + "ELBOW").X_PJ.translation().norm(), 0.25, 1e-12);
    const Eigen::Vector3d forearm =
        joint(s + "WRIST_Y").X_PJ.translation() + joint(s + "WRIST_P").X_PJ.translation();
    EXPECT_NEAR(forearm.norm(), 0.25, 1e-12);
  }
}

TEST(Hrp2Urdf, EveryLinkHasAPhysicalInertiaAndACollisionShape) {
  for (const Link& l : hrp2().links) {
    EXPECT_TRUE(l.inertia_kgm2.isApprox(l.inertia_kgm2.transpose())) << l.name;
    EXPECT_FALSE(l.inertia_kgm2.isIdentity(1e-9)) << l.name;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(l.inertia_kgm2);
    const Eigen::Vector3d e = es.eigenvalues();  // ascending
    EXPECT_GT(e(0), 0.0) << l.name << " not positive definite";
    EXPECT_GE(e(0) + e(1), e(2)) << l.name << " violates the triangle inequality";
    // A rigid body of this mass and plausible size: no moment above m * (1 m)^2 / 2.
    EXPECT_LT(e(2), 0.5 * l.mass_kg) << l.name;
    EXPECT_FALSE(l.collisions.empty()) << l.name;
  }
}

TEST(Hrp2Urdf, FootSoleAndSensorFramesAreWhereTheFactsPutThem) {
  const RobotModel& m = hrp2();
  for (int foot : {kRight, kLeft}) {
    const std::string s = foot == kRight ? "R_" : "L_";
    const double outward = foot == kRight ? -1.0 : 1.0;
    const int foot_link = joint(s + "ANKLE_R").child_link;
    const Frame& sole = m.frame(s + "SOLE");
    const Frame& ft = m.frame(s + "ANKLE_FT");
    EXPECT_EQ(sole.link, foot_link);
    EXPECT_EQ(ft.link, foot_link);
    EXPECT_TRUE(sole.X_LF.linear().isIdentity(1e-12));
    EXPECT_TRUE(sole.X_LF.translation().isApprox(Eigen::Vector3d(0.0153, outward * 0.010, -0.105), 1e-12));
    // The force sensor sits between the ankle joint and the sole, under the ankle.
    EXPECT_LT(ft.X_LF.translation().z(), 0.0);
    EXPECT_GT(ft.X_LF.translation().z(), -0.105);
    EXPECT_LT(ft.X_LF.translation().head<2>().norm(), 1e-12);
    // The foot's collision is the sole box; the sole frame is the centre of its bottom face.
    const Link& l = m.links[static_cast<std::size_t>(foot_link)];
    ASSERT_EQ(l.collisions.size(), 1u);
    const Geometry& g = l.collisions[0];
    ASSERT_EQ(g.type, Geometry::Type::kBox);
    EXPECT_NEAR(g.box_size_m.x(), 0.2172, 1e-12);
    EXPECT_NEAR(g.box_size_m.y(), 0.138, 1e-12);
    EXPECT_TRUE(g.X_LG.linear().isIdentity(1e-12));
    const Eigen::Vector3d bottom_centre = g.X_LG.translation() - Eigen::Vector3d(0, 0, g.box_size_m.z() / 2);
    EXPECT_TRUE(bottom_centre.isApprox(sole.X_LF.translation(), 1e-12)) << bottom_centre.transpose();
  }
  const Frame& imu = m.frame("IMU");
  EXPECT_EQ(imu.link, 0);
}

TEST(Hrp2Urdf, LimitsAreMirroredAndContainTheHalfSittingPosture) {
  const RobotModel& m = hrp2();
  const auto q = half_sitting_posture();
  for (int a = 0; a < kNumJoints; ++a) {
    const Joint& j = m.joints[static_cast<std::size_t>(m.joint_of_actuated[static_cast<std::size_t>(a)])];
    EXPECT_GT(q[static_cast<std::size_t>(a)], j.lower_rad) << j.name;
    EXPECT_LT(q[static_cast<std::size_t>(a)], j.upper_rad) << j.name;
    EXPECT_GE(j.velocity_rad_s, 3.0) << j.name;
    EXPECT_LE(j.velocity_rad_s, 7.0) << j.name;
  }
  const double d = M_PI / 180.0;
  EXPECT_NEAR(joint("R_HIP_Y").lower_rad, -45 * d, 1e-9);
  EXPECT_NEAR(joint("R_HIP_Y").upper_rad, 30 * d, 1e-9);
  EXPECT_NEAR(joint("R_HIP_P").lower_rad, -125 * d, 1e-9);
  EXPECT_NEAR(joint("R_HIP_P").upper_rad, 42 * d, 1e-9);
  EXPECT_NEAR(joint("R_KNEE").lower_rad, 0.0, 1e-9);
  EXPECT_NEAR(joint("R_KNEE").upper_rad, 150 * d, 1e-9);
  EXPECT_NEAR(joint("R_ANKLE_P").lower_rad, -75 * d, 1e-9);
  EXPECT_NEAR(joint("R_ANKLE_P").upper_rad, 42 * d, 1e-9);
  EXPECT_NEAR(joint("R_ANKLE_R").lower_rad, -20 * d, 1e-9);
  EXPECT_NEAR(joint("R_ANKLE_R").upper_rad, 35 * d, 1e-9);
  EXPECT_NEAR(joint("R_HIP_R").lower_rad, -35 * d, 1e-9);
  EXPECT_NEAR(joint("R_HIP_R").upper_rad, 20 * d, 1e-9);
  // Roll and yaw limits mirror between the sides; pitch limits are equal.
  for (int i = 0; i < JointIndex::kLegJoints; ++i) {
    const Joint& r = joint(kJointNames[static_cast<std::size_t>(JointIndex::kRightLeg + i)]);
    const Joint& l = joint(kJointNames[static_cast<std::size_t>(JointIndex::kLeftLeg + i)]);
    const bool pitch = r.axis.y() > 0.5;
    EXPECT_NEAR(l.lower_rad, pitch ? r.lower_rad : -r.upper_rad, 1e-12) << l.name;
    EXPECT_NEAR(l.upper_rad, pitch ? r.upper_rad : -r.lower_rad, 1e-12) << l.name;
    EXPECT_EQ(l.effort_nm, r.effort_nm) << l.name;
    EXPECT_GE(r.effort_nm, 150.0) << r.name;
  }
  EXPECT_GE(joint("R_KNEE").effort_nm, 250.0);
  EXPECT_GE(joint("R_HIP_P").effort_nm, 250.0);
}

TEST(Hrp2Urdf, PassesCheckUrdf) {
  ASSERT_TRUE(command_exists("check_urdf"))
      << "check_urdf not found: install liburdfdom-tools (the project's install script lists it)";
  EXPECT_EQ(std::system(("check_urdf '" + kUrdfPath + "' > /dev/null 2>&1").c_str()), 0);
}

TEST(Hrp2Urdf, IsTheOutputOfItsGeneratorScript) {
  if (!command_exists("python3")) GTEST_SKIP() << "python3 not found; cannot rerun " << kScriptPath;
  const std::string out = std::string(BIPED_BINARY_DIR) + "/urdf_loader_test_generated.urdf";
  ASSERT_EQ(std::system(("python3 '" + kScriptPath + "' '" + out + "' 2> /dev/null").c_str()), 0);
  EXPECT_TRUE(read_text(out) == read_text(kUrdfPath))
      << "data/hrp2/hrp2.urdf differs from what make_hrp2_urdf.py generates: rerun the script";
}

TEST(Hrp2Urdf, KeepsItsSourceTextWhichSaysWhatItIs) {
  const std::string& xml = hrp2().urdf_xml;
  EXPECT_EQ(xml, read_text(kUrdfPath));
  // The head comment names the model an approximation and the script that generated it.
  const std::size_t robot_tag = xml.find("<robot");
  ASSERT_NE(robot_tag, std::string::npos);
  const std::string head = xml.substr(0, robot_tag);
  EXPECT_NE(head.find("APPROXIMATION of HRP-2"), std::string::npos);
  EXPECT_NE(head.find("make_hrp2_urdf.py"), std::string::npos);
}

// ---- Bad input: each an InputError naming the file and the problem. ----

void expect_input_error(const std::string& path, const std::string& problem) {
  try {
    load_urdf_file(path);
    ADD_FAILURE() << "no InputError for " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << "message does not name the file: " << msg;
    EXPECT_NE(msg.find(problem), std::string::npos) << "message does not name the problem: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type for " << path << ": " << e.what();
  }
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the URDF";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(UrdfLoaderBadInput, MissingFile) {
  expect_input_error(std::string(BIPED_BINARY_DIR) + "/no_such_robot.urdf", "cannot open");
}

TEST(UrdfLoaderBadInput, UnparsableXml) {
  const std::string text = read_text(kUrdfPath);
  expect_input_error(write_temp("truncated", text.substr(0, text.size() / 2)), "not a parsable URDF");
  expect_input_error(write_temp("not_xml", "this is not xml <<<"), "not a parsable URDF");
}

TEST(UrdfLoaderBadInput, MissingRequiredJoint) {
  const std::string text = replaced(read_text(kUrdfPath), "<joint name=\"L_KNEE\"", "<joint name=\"L_KNEE_2\"");
  const std::string path = write_temp("no_l_knee", text);
  expect_input_error(path, "'L_KNEE' is missing");
}

TEST(UrdfLoaderBadInput, ExtraActuatedJoint) {
  // A revolute joint the project does not drive is an error too (it would be left unactuated).
  const std::string text = replaced(read_text(kUrdfPath), "<joint name=\"IMU_FIXED\" type=\"fixed\">",
                                    "<joint name=\"IMU_FIXED\" type=\"revolute\"><axis xyz=\"1 0 0\"/>"
                                    "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>");
  expect_input_error(write_temp("extra_joint", text), "'IMU_FIXED'");
}

TEST(UrdfLoaderBadInput, MissingRequiredFrame) {
  std::string text = read_text(kUrdfPath);
  const std::size_t begin = text.find("<joint name=\"IMU_FIXED\"");
  const std::string link = "<link name=\"IMU\"/>";
  const std::size_t end = text.find(link);
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  ASSERT_LT(begin, end);
  text.erase(begin, end + link.size() - begin);
  ASSERT_EQ(text.find("\"IMU\""), std::string::npos);
  expect_input_error(write_temp("no_imu", text), "'IMU' is missing");
}

}  // namespace
}  // namespace biped
