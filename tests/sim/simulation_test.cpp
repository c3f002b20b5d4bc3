// The ODE simulation in closed loop with a servo-held posture: standing, sensors, determinism.
#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>

#include "base/input_error.h"
#include "robot/urdf_loader.h"

namespace biped::sim {
namespace {

const RobotModel& model() {
  static const RobotModel m = load_urdf_file("data/hrp2/hrp2.urdf");
  return m;
}

// Noise-free sensors: these tests compare readings with the physics (the noise has its own tests).
SimSetup standing_setup(UpperBody mode) {
  SimSetup s;
  s.params.sensor_noise = false;
  s.upper_body = mode;
  s.initial_q_rad = half_sitting_posture();
  return s;
}

JointCommand hold() {
  JointCommand c;
  c.q_des_rad = half_sitting_posture();
  return c;
}

double tilt_deg(const Eigen::Isometry3d& X) {
  return std::acos(std::clamp(X.linear()(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
}

// Mass of the links below the ankle force sensors (the feet).
double foot_mass_kg(const RobotModel& m) {
  return m.links[static_cast<std::size_t>(m.frame(FrameNames::kRightSole).link)].mass_kg +
         m.links[static_cast<std::size_t>(m.frame(FrameNames::kLeftSole).link)].mass_kg;
}

// FNV-1a over the bytes of every double of a frame.
std::uint64_t hash_frame(std::uint64_t h, const SensorFrame& f) {
  auto mix = [&h](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= b[i];
      h *= 1099511628211ull;
    }
  };
  mix(&f.tick, sizeof f.tick);
  mix(&f.time_s, sizeof f.time_s);
  mix(f.q_rad.data(), sizeof(double) * f.q_rad.size());
  mix(f.dq_rad_s.data(), sizeof(double) * f.dq_rad_s.size());
  for (const Wrench& w : f.ankle_ft) {
    mix(w.force_n.data(), 24);
    mix(w.torque_nm.data(), 24);
  }
  mix(f.imu.gyro_rad_s.data(), 24);
  mix(f.imu.accel_m_s2.data(), 24);
  return h;
}

// 2000 control ticks of a servo-held robot whose command sways the hips, with noise on.
std::uint64_t run_hash(UpperBody mode) {
  SimSetup s = standing_setup(mode);
  s.params.sensor_noise = true;
  s.seed = 7;
  Simulation sim(model(), s);
  std::uint64_t h = 1469598103934665603ull;
  JointCommand c = hold();
  for (int k = 0; k < 2000; ++k) {
    const double sway = 0.05 * std::sin(2.0 * M_PI * 0.5 * k * kControlPeriod_s);
    c.q_des_rad[JointIndex::kRightLeg + 1] = sway;
    c.q_des_rad[JointIndex::kLeftLeg + 1] = sway;
    c.q_des_rad[JointIndex::kRightLeg + 5] = -sway;
    c.q_des_rad[JointIndex::kLeftLeg + 5] = -sway;
    h = hash_frame(h, sim.step(c));
  }
  return h;
}

class Standing : public ::testing::TestWithParam<UpperBody> {};

TEST_P(Standing, HoldsHalfSittingForTenSeconds) {
  Simulation sim(model(), standing_setup(GetParam()));
  const Eigen::Vector3d waist0 = sim.truth().X_W_waist.translation();
  const auto sole0 = sim.truth().X_W_sole;
  EXPECT_NEAR(waist0.z(), 0.649, 0.01);
  const JointCommand c = hold();
  double max_drift = 0, max_tilt = 0, max_slide = 0;
  const double weight_above_n = (model().total_mass_kg() - foot_mass_kg(model())) * 9.81;
  for (int k = 0; k < 2000; ++k) {
    const SensorFrame& f = sim.step(c);
    const GroundTruth& t = sim.truth();
    max_drift = std::max(max_drift, std::fabs(t.X_W_waist.translation().z() - waist0.z()));
    max_tilt = std::max(max_tilt, tilt_deg(t.X_W_waist));
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d d = t.X_W_sole[static_cast<std::size_t>(i)].translation() - sole0[static_cast<std::size_t>(i)].translation();
      max_slide = std::max(max_slide, d.head<2>().norm());
    }
    if (k >= 200) {  // settled after 1 s
      const double fz = f.ankle_ft[0].force_n[2] + f.ankle_ft[1].force_n[2];
      ASSERT_NEAR(fz, weight_above_n, 0.01 * weight_above_n) << "tick " << k;
    }
  }
  EXPECT_LT(max_drift, 0.005);
  EXPECT_LT(max_tilt, 1.0);
  EXPECT_LT(max_slide, 0.002);
}

INSTANTIATE_TEST_SUITE_P(BothModes, Standing, ::testing::Values(UpperBody::kLocked, UpperBody::kFull),
                         [](const auto& info) { return info.param == UpperBody::kLocked ? "locked" : "full"; });

TEST(Terrain, TheRobotStandsTwoCentimetresHigherOnATwoCentimetreTile) {
  SimSetup flat = standing_setup(UpperBody::kLocked);
  SimSetup raised = flat;
  raised.terrain.push_back(TerrainTile{{0.0, 0.0}, 0.6, {0.02, 0.02, 0.02, 0.02}});
  Simulation a(model(), flat), b(model(), raised);
  for (int k = 0; k < 400; ++k) {
    a.step(hold());
    b.step(hold());
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(b.truth().X_W_sole[static_cast<std::size_t>(i)].translation().z() -
                    a.truth().X_W_sole[static_cast<std::size_t>(i)].translation().z(), 0.02, 2e-4);
  }
  EXPECT_NEAR(b.truth().X_W_waist.translation().z() - a.truth().X_W_waist.translation().z(), 0.02, 2e-4);
  EXPECT_LT(tilt_deg(b.truth().X_W_waist), 0.5);
}

// A sole resting across the diagonal of a sloped tile's top touches both of its triangles;
// ODE's box-trimesh collider reports the points on their shared edge once per triangle. Each
// point must be one contact (two identical constraint rows make the LCP degenerate: "LCP
// internal error"), and the solver never complains.
TEST(Contacts, ASoleAcrossATilesDiagonalHasNoDuplicatePointsAndTheSolverNoWarning) {
  SimSetup s = standing_setup(UpperBody::kLocked);
  // 1 cm rise over 1 m toward +x, both triangles coplanar; the diagonal y = x runs under both soles.
  s.terrain.push_back(TerrainTile{{0.0, 0.0}, 1.0, {0.0, 0.01, 0.01, 0.0}});
  Simulation sim(model(), s);
  int most_points = 0;
  for (int k = 0; k < 400; ++k) {
    sim.step(hold());
    const GroundTruth& truth = sim.truth();
    for (std::size_t f = 0; f < 2; ++f) {
      const int n = std::min(truth.contact_count[f], kMaxTruthContacts);
      most_points = std::max(most_points, n);
      for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
          const double d = (truth.contact_points_m[f][static_cast<std::size_t>(i)] -
                            truth.contact_points_m[f][static_cast<std::size_t>(j)]).norm();
          ASSERT_GT(d, 1e-4) << "tick " << k << ", foot " << f << ": points " << i << " and " << j;
        }
      }
    }
  }
  EXPECT_GE(most_points, 4);  // the soles do rest on the tile
  EXPECT_EQ(sim.solver_messages(), 0u);
  EXPECT_LT(tilt_deg(sim.truth().X_W_waist), 1.0);
}

TEST(Sensors, AccelerometerReadsPlusGUpwardAtRest) {
  Simulation sim(model(), standing_setup(UpperBody::kLocked));
  const JointCommand c = hold();
  for (int k = 0; k < 400; ++k) sim.step(c);
  const ImuReading& imu = sim.sensors().imu;
  EXPECT_NEAR(imu.accel_m_s2[2], 9.81, 0.02);
  EXPECT_NEAR(imu.accel_m_s2[0], 0.0, 0.02);
  EXPECT_NEAR(imu.accel_m_s2[1], 0.0, 0.02);
  for (double w : imu.gyro_rad_s) EXPECT_NEAR(w, 0.0, 1e-3);
  EXPECT_NEAR(sim.truth().X_W_waist.linear()(2, 2), 1.0, 1e-8);  // upright: the truth, not a sensor
}

TEST(Sensors, EncodersReadTheInitialPosture) {
  Simulation sim(model(), standing_setup(UpperBody::kFull));
  const auto q0 = half_sitting_posture();
  for (int a = 0; a < kNumJoints; ++a) EXPECT_NEAR(sim.sensors().q_rad[static_cast<std::size_t>(a)], q0[static_cast<std::size_t>(a)], 1e-9) << kJointNames[static_cast<std::size_t>(a)];
}

// The links the simulation fuses with their parent (the locked upper body) keep their pose
// relative to it; every other link has a joint of its own that moves.
TEST(Truth, RigidLinksAreTheLockedUpperBodyAndKeepTheirRelativePose) {
  for (UpperBody mode : {UpperBody::kLocked, UpperBody::kFull}) {
    Simulation sim(model(), standing_setup(mode));
    const auto relative = [&](std::size_t l) {
      const int pj = model().links[l].parent_joint;
      const std::size_t parent = static_cast<std::size_t>(model().joints[static_cast<std::size_t>(pj)].parent_link);
      return Eigen::Isometry3d(sim.truth().link_poses[parent].inverse() * sim.truth().link_poses[l]);
    };
    std::vector<Eigen::Isometry3d> X0(model().links.size());
    std::size_t rigid = 0;
    EXPECT_FALSE(sim.link_rigid_to_parent(0));
    for (std::size_t l = 1; l < model().links.size(); ++l) {
      const int actuated = model().joints[static_cast<std::size_t>(model().links[l].parent_joint)].actuated_index;
      EXPECT_EQ(sim.link_rigid_to_parent(l), mode == UpperBody::kLocked && actuated >= JointIndex::kChest) << model().links[l].name;
      rigid += sim.link_rigid_to_parent(l);
      X0[l] = relative(l);
    }
    EXPECT_EQ(rigid, mode == UpperBody::kLocked ? static_cast<std::size_t>(kNumJoints - JointIndex::kChest) : 0u);
    const JointCommand c = hold();
    for (int k = 0; k < 200; ++k) sim.step(c);
    for (std::size_t l = 1; l < model().links.size(); ++l) {
      if (!sim.link_rigid_to_parent(l)) continue;
      EXPECT_LT((relative(l).matrix() - X0[l].matrix()).cwiseAbs().maxCoeff(), 1e-12) << model().links[l].name;
    }
  }
}

TEST(Sensors, PushOnTheWaistShowsInAnkleForcesAndTorques) {
  Simulation sim(model(), standing_setup(UpperBody::kLocked));
  const JointCommand c = hold();
  for (int k = 0; k < 400; ++k) sim.step(c);
  const SensorFrame before = sim.sensors();
  const double push_n = 30.0;
  const Eigen::Vector3d at = sim.truth().X_W_waist.translation();
  sim.set_test_push_on_waist(Eigen::Vector3d(push_n, 0, 0), at);
  for (int k = 0; k < 400; ++k) sim.step(c);
  const SensorFrame after = sim.sensors();
  // The ground holds the push back: the sensors see the feet pulling the legs backward...
  const double fx = after.ankle_ft[0].force_n[0] + after.ankle_ft[1].force_n[0];
  EXPECT_NEAR(fx, -push_n, 1.0);
  // ...and a pitch torque of the push times its height above the sensors, with the sign of a
  // wrench that resists forward toppling (negative about +y for a forward push).
  const Frame& ft = model().frame(FrameNames::kRightAnkleFt);
  const double sensor_z = (sim.truth().link_poses[static_cast<std::size_t>(ft.link)] * ft.X_LF).translation().z();
  const double expected = -push_n * (at.z() - sensor_z);
  const double dty = (after.ankle_ft[0].torque_nm[1] + after.ankle_ft[1].torque_nm[1]) -
                     (before.ankle_ft[0].torque_nm[1] + before.ankle_ft[1].torque_nm[1]);
  EXPECT_NEAR(dty, expected, 0.05 * std::fabs(expected));
  // The robot stays up: the servos hold it.
  EXPECT_LT(tilt_deg(sim.truth().X_W_waist), 1.0);
}

TEST(Sensors, TrueZmpMatchesTheSensorCentreOfPressureAtRest) {
  Simulation sim(model(), standing_setup(UpperBody::kLocked));
  const JointCommand c = hold();
  for (int k = 0; k < 400; ++k) sim.step(c);
  // Centre of pressure of each foot from its sensor wrench, on the sole plane.
  double num_x = 0, fz = 0;
  for (int i = 0; i < 2; ++i) {
    const Frame& fr = model().frame(i == 0 ? FrameNames::kRightAnkleFt : FrameNames::kLeftAnkleFt);
    const Frame& so = model().frame(i == 0 ? FrameNames::kRightSole : FrameNames::kLeftSole);
    const double h = so.X_LF.translation().z() - fr.X_LF.translation().z();  // sole below sensor
    const Wrench& w = sim.sensors().ankle_ft[static_cast<std::size_t>(i)];
    const double px = (-w.torque_nm[1] + h * w.force_n[0]) / w.force_n[2];
    const Eigen::Vector3d p = sim.truth().link_poses[static_cast<std::size_t>(fr.link)] * fr.X_LF * Eigen::Vector3d(px, 0, h);
    num_x += p.x() * w.force_n[2];
    fz += w.force_n[2];
  }
  // The feet's own weight (below the sensors) shifts the true ZMP slightly: within 2 mm.
  EXPECT_NEAR(num_x / fz, sim.truth().zmp_m.x(), 0.002);
}

TEST(Determinism, TwoRunsInOneProcessAreBitIdentical) {
  EXPECT_EQ(run_hash(UpperBody::kLocked), run_hash(UpperBody::kLocked));
}

TEST(Determinism, TwoProcessesAreBitIdentical) {
  if (std::getenv("BIPED_PRINT_HASH")) {
    std::printf("HASH %llu\n", static_cast<unsigned long long>(run_hash(UpperBody::kLocked)));
    return;
  }
  char self[4096] = {};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  ASSERT_GT(n, 0);
  const std::string out = std::string(BIPED_BINARY_DIR) + "/sim_hash_child.txt";
  const std::string cmd = std::string("BIPED_PRINT_HASH=1 '") + self +
                          "' --gtest_filter=Determinism.TwoProcessesAreBitIdentical > '" + out + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(out);
  std::string line, hash;
  while (std::getline(in, line)) {
    if (line.rfind("HASH ", 0) == 0) hash = line.substr(5);
  }
  ASSERT_FALSE(hash.empty());
  EXPECT_EQ(hash, std::to_string(run_hash(UpperBody::kLocked)));
}

TEST(Determinism, TwoThreadsMatchTheirSingleThreadRuns) {
  const std::uint64_t locked = run_hash(UpperBody::kLocked);
  const std::uint64_t full = run_hash(UpperBody::kFull);
  std::uint64_t a = 0, b = 0;
  std::thread ta([&] { a = run_hash(UpperBody::kLocked); });
  std::thread tb([&] { b = run_hash(UpperBody::kFull); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, locked);
  EXPECT_EQ(b, full);
}

TEST(Determinism, NoiseChangesTheStreamAndTheSeedMatters) {
  SimSetup s = standing_setup(UpperBody::kLocked);
  s.params.sensor_noise = true;
  s.seed = 1;
  Simulation a(model(), s);
  s.seed = 2;
  Simulation b(model(), s);
  const SensorFrame& fa = a.step(hold());
  const SensorFrame& fb = b.step(hold());
  EXPECT_NE(fa.q_rad[3], fb.q_rad[3]);
}

// The servo rows left unbounded while within their torque limit (the fast path) must give the
// solution of the reference formulation with every servo row bounded.
double max_encoder_difference(double effort_scale, double amplitude_rad, int ticks, std::uint64_t* repeats,
                              const std::string& fast_stepper = "world_step", bool airborne = false,
                              bool reference_bounded = true) {
  auto setup = [&](bool always_bounded, const std::string& stepper) {
    SimSetup s = standing_setup(UpperBody::kFull);
    if (airborne) {
      s.params.gravity_m_s2 = 0.0;
      s.params.spawn_clearance_m = 0.1;
    }
    s.params.servo.effort_scale = effort_scale;
    s.params.servo.always_bounded = always_bounded;
    s.params.stepper = stepper;
    return s;
  };
  Simulation ref(model(), setup(reference_bounded, "world_step")), fast(model(), setup(false, fast_stepper));
  JointCommand c = hold();
  double max_diff = 0.0;
  for (int k = 0; k < ticks; ++k) {
    const double sway = amplitude_rad * std::sin(2.0 * M_PI * k * kControlPeriod_s);
    for (int a = 0; a < kNumJoints; ++a) {
      c.q_des_rad[static_cast<std::size_t>(a)] = half_sitting_posture()[static_cast<std::size_t>(a)] + ((a % 2) ? sway : -sway);
    }
    const SensorFrame& fr = ref.step(c);
    const SensorFrame& ff = fast.step(c);
    for (int a = 0; a < kNumJoints; ++a) {
      max_diff = std::max(max_diff, std::fabs(fr.q_rad[static_cast<std::size_t>(a)] - ff.q_rad[static_cast<std::size_t>(a)]));
    }
  }
  *repeats = fast.repeated_physics_steps();
  return max_diff;
}

TEST(Servos, UnboundedFastPathMatchesAllBoundedWhenNoServoSaturates) {
  std::uint64_t repeats = 99;
  EXPECT_LT(max_encoder_difference(1.0, 0.0, 400, &repeats), 1e-9);
  EXPECT_EQ(repeats, 0u);
}

TEST(Servos, SaturatedServosAreBoundedAndMatchTheReference) {
  // Weak servos (a fifth of the URDF efforts) driven hard: several saturate, so the fast path
  // must bound them (solving those steps again); the motion must still follow the reference.
  std::uint64_t repeats = 0;
  const double diff = max_encoder_difference(0.2, 0.3, 60, &repeats);
  EXPECT_GT(repeats, 0u);
  EXPECT_LT(diff, 1e-4);
}

// The tree stepper bounds the servos that saturate the same way as world_step's fast path (its
// own solve again, nothing moved yet) and follows it, standing and in the air; in the air (no
// friction) it also follows dWorldStep with every servo bounded. (Standing, the fast path and
// the all-bounded reference can differ a little: ODE bounds friction by the normal forces of
// the solve without friction, in which a servo within its effort in the end may be saturated.)
TEST(Servos, TreeStepBoundsSaturatedServosAsWorldStepDoes) {
  for (const bool airborne : {false, true}) {
    std::uint64_t repeats = 0;
    const double diff = max_encoder_difference(0.2, 0.3, 100, &repeats, "tree_step", airborne, false);
    EXPECT_GT(repeats, 0u);
    EXPECT_LT(diff, 1e-9) << (airborne ? "in the air" : "standing");
  }
  std::uint64_t repeats = 0;
  EXPECT_LT(max_encoder_difference(0.2, 0.3, 100, &repeats, "tree_step", true, true), 1e-9);
}

// HRP-2's shock absorber (sim.foot_compliance): standing still, each foot sinks onto its sole
// plate by the sensor's vertical force over the element's stiffness (the sensor reads what the
// element carries), and the two sensors together carry the weight of everything but the plates.
TEST(FootCompliance, ThePlateSinksByTheSensorForceOverTheStiffness) {
  SimSetup s = standing_setup(UpperBody::kLocked);
  s.params.foot_compliance.enabled = true;
  const sim::FootComplianceParams& fc = s.params.foot_compliance;
  Simulation sim(model(), s);
  for (int k = 0; k < 300; ++k) sim.step(hold());  // 1.5 s: the bounce has died out
  const GroundTruth& t = sim.truth();
  const SensorFrame& f = sim.sensors();
  const double g = s.params.gravity_m_s2;
  double sum_fz = 0.0;
  for (int foot = 0; foot < 2; ++foot) {
    const Frame& sole = model().frame(foot == kRight ? FrameNames::kRightSole : FrameNames::kLeftSole);
    // Where the sole would be on a rigid foot, and where the plate is: the element compressed
    // puts the plate above that.
    const Eigen::Isometry3d rigid = t.link_poses[static_cast<std::size_t>(sole.link)] * sole.X_LF;
    const double compression_m = (rigid.inverse() * t.X_W_sole[static_cast<std::size_t>(foot)]).translation().z();
    const double fz = f.ankle_ft[static_cast<std::size_t>(foot)].force_n[2];
    sum_fz += fz;
    EXPECT_GT(fz, 200.0);
    EXPECT_NEAR(compression_m, fz / fc.vertical_stiffness_n_m, 0.03 * fz / fc.vertical_stiffness_n_m) << "foot " << foot;
  }
  EXPECT_NEAR(sum_fz, (model().total_mass_kg() - 2.0 * fc.sole_plate_mass_kg) * g, 0.01 * model().total_mass_kg() * g);
  // The robot stands on the plates (it leans a little: the half-sitting centre of mass is not
  // over the soles' centres, and 400 N m/rad per foot gives way to that torque).
  EXPECT_LT(tilt_deg(t.X_W_waist), 5.0);
}

// ... and turns against the sensor's torque: a push forward moves the centre of pressure toward
// the toes (a negative pitch torque of the ground on the foot, about the sole origin) and tips
// the foot, ankle and all, forward over its plate, which stays flat on the ground: relative to
// the foot the plate pitches by the torque over the rotational stiffness.
TEST(FootCompliance, ThePlateTurnsByTheTorqueOverTheStiffness) {
  SimSetup s = standing_setup(UpperBody::kLocked);
  s.params.foot_compliance.enabled = true;
  s.params.foot_compliance.rotational_stiffness_nm_rad = 2000.0;
  const double K = s.params.foot_compliance.rotational_stiffness_nm_rad;
  Simulation sim(model(), s);
  const Eigen::Vector3d waist = sim.truth().X_W_waist.translation();
  sim.set_test_push_on_waist(Eigen::Vector3d(40.0, 0.0, 0.0), waist);
  for (int k = 0; k < 300; ++k) sim.step(hold());
  const GroundTruth& t = sim.truth();
  for (int foot = 0; foot < 2; ++foot) {
    const Frame& sole = model().frame(foot == kRight ? FrameNames::kRightSole : FrameNames::kLeftSole);
    const Frame& ft = model().frame(foot == kRight ? FrameNames::kRightAnkleFt : FrameNames::kLeftAnkleFt);
    const Eigen::Isometry3d rigid = t.link_poses[static_cast<std::size_t>(sole.link)] * sole.X_LF;
    const Eigen::Matrix3d R_rel = (rigid.inverse() * t.X_W_sole[static_cast<std::size_t>(foot)]).linear();
    const double plate_pitch_rad = std::atan2(-R_rel(2, 0), R_rel(2, 2));
    // The sensor's torque about the sole origin, sole frame.
    const Eigen::Isometry3d X_S_ft = sole.X_LF.inverse() * ft.X_LF;
    const auto& w = sim.sensors().ankle_ft[static_cast<std::size_t>(foot)];
    const Eigen::Vector3d F = X_S_ft.linear() * Eigen::Vector3d(w.force_n[0], w.force_n[1], w.force_n[2]);
    const Eigen::Vector3d T = X_S_ft.linear() * Eigen::Vector3d(w.torque_nm[0], w.torque_nm[1], w.torque_nm[2]) +
                              X_S_ft.translation().cross(F);
    EXPECT_LT(T.y(), -5.0) << "the push loads the toes";
    EXPECT_NEAR(plate_pitch_rad, T.y() / K, 0.1 * std::fabs(T.y() / K)) << "foot " << foot;
  }
}

// With the compliant foot the tree stepper hands the step to dWorldStep (it simulates hinges
// only): the same readings, bit for bit.
TEST(FootCompliance, TreeStepRunsItWithWorldStep) {
  SimSetup a = standing_setup(UpperBody::kLocked);
  a.params.foot_compliance.enabled = true;
  a.params.stepper = "world_step";
  SimSetup b = a;
  b.params.stepper = "tree_step";
  Simulation sa(model(), a), sb(model(), b);
  for (int k = 0; k < 20; ++k) ASSERT_EQ(sa.step(hold()).ankle_ft[0].force_n, sb.step(hold()).ankle_ft[0].force_n);
}

// A rigid foot is as before: the same sensor readings as without the group.
TEST(FootCompliance, OffLeavesTheRigidFoot) {
  SimSetup a = standing_setup(UpperBody::kLocked), b = a;
  b.params.foot_compliance = sim::FootComplianceParams{};
  b.params.foot_compliance.rotational_stiffness_nm_rad = 1234.0;  // ignored while disabled
  Simulation sa(model(), a), sb(model(), b);
  for (int k = 0; k < 20; ++k) ASSERT_EQ(sa.step(hold()).ankle_ft[0].force_n, sb.step(hold()).ankle_ft[0].force_n);
}

// The stepper's accuracy (issue 32): world_step holds the hinges together to
// within 0.1 mm while the servos swing the legs standing, and in free fall without gravity (no
// contact, no external force) it keeps the centre of mass still while the joints move; the
// iterative quick_step at 20 iterations, twice as fast, lets the joints come apart far more.
double max_anchor_error_while_swaying(const std::string& stepper, int iterations) {
  SimSetup s = standing_setup(UpperBody::kLocked);
  s.params.stepper = stepper;
  s.params.quick_step_iterations = iterations;
  Simulation sim(model(), s);
  JointCommand c = hold();
  double e = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double sway = 0.1 * std::sin(2.0 * M_PI * k * kControlPeriod_s);
    for (int a = 0; a < 12; ++a) c.q_des_rad[static_cast<std::size_t>(a)] = half_sitting_posture()[static_cast<std::size_t>(a)] + (a % 6 == 3 ? sway : 0.0);
    sim.step(c);
    e = std::max(e, sim.max_hinge_anchor_error_m());
  }
  return e;
}

TEST(Stepper, WorldStepHoldsTheJointsTogether) {
  const double world = max_anchor_error_while_swaying("world_step", 50);
  EXPECT_LT(world, 1e-4);
  EXPECT_GT(max_anchor_error_while_swaying("quick_step", 20), 3.0 * world);
}

// The tree stepper solves dWorldStep's equations: the joints hold as tightly.
TEST(Stepper, TreeStepHoldsTheJointsTogetherAsWorldStepDoes) {
  const double world = max_anchor_error_while_swaying("world_step", 50);
  const double tree = max_anchor_error_while_swaying("tree_step", 50);
  EXPECT_LT(tree, 1e-4);
  EXPECT_LE(tree, 1.1 * world);
}

// Two seconds of standing with the legs swaying, both upper-body models: the tree stepper's
// robot moves as dWorldStep's (the same equations and LCP solution; the order of rounding
// differs) and its force sensors read the same. The lateral forces agree less closely: the two
// feet squeeze the ground between them, an internal force of the loop closed through the ground
// that only the friction rows' small CFM determines.
class TreeStep : public ::testing::TestWithParam<UpperBody> {};

TEST_P(TreeStep, StandsAndSwaysAsWithWorldStep) {
  SimSetup a = standing_setup(GetParam()), b = a;
  b.params.stepper = "tree_step";
  Simulation world(model(), a), tree(model(), b);
  JointCommand c = hold();
  double waist = 0.0, q = 0.0, force = 0.0, lateral = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double sway = 0.05 * std::sin(2.0 * M_PI * 0.5 * k * kControlPeriod_s);
    c.q_des_rad[JointIndex::kRightLeg + 1] = sway;
    c.q_des_rad[JointIndex::kLeftLeg + 1] = sway;
    c.q_des_rad[JointIndex::kRightLeg + 5] = -sway;
    c.q_des_rad[JointIndex::kLeftLeg + 5] = -sway;
    const SensorFrame& fw = world.step(c);
    const SensorFrame& ft = tree.step(c);
    waist = std::max(waist, (world.truth().X_W_waist.translation() - tree.truth().X_W_waist.translation()).norm());
    for (int j = 0; j < kNumJoints; ++j) q = std::max(q, std::fabs(fw.q_rad[static_cast<std::size_t>(j)] - ft.q_rad[static_cast<std::size_t>(j)]));
    for (int f = 0; f < 2; ++f) {
      for (int i = 0; i < 3; ++i) {
        const double d = std::fabs(fw.ankle_ft[static_cast<std::size_t>(f)].force_n[static_cast<std::size_t>(i)] -
                                   ft.ankle_ft[static_cast<std::size_t>(f)].force_n[static_cast<std::size_t>(i)]);
        (i == 2 ? force : lateral) = std::max(i == 2 ? force : lateral, d);
      }
    }
  }
  std::printf("largest differences: waist %.3g m, joints %.3g rad, vertical force %.3g N, lateral %.3g N\n", waist, q,
              force, lateral);
  EXPECT_LT(waist, 1e-9);    // m
  EXPECT_LT(q, 1e-9);        // rad
  EXPECT_LT(force, 1e-4);    // N, of about 290 N per foot
  EXPECT_LT(lateral, 0.05);  // N
  EXPECT_EQ(tree.solver_messages(), 0u);
}

INSTANTIATE_TEST_SUITE_P(BothModes, TreeStep, ::testing::Values(UpperBody::kLocked, UpperBody::kFull),
                         [](const auto& info) { return info.param == UpperBody::kLocked ? "locked" : "full"; });

class StepperWithoutGravity : public ::testing::TestWithParam<const char*> {};

TEST_P(StepperWithoutGravity, WithoutGravityOrContactTheCentreOfMassStaysStill) {
  SimSetup s = standing_setup(UpperBody::kLocked);
  s.params.stepper = GetParam();
  s.params.gravity_m_s2 = 0.0;
  s.params.spawn_clearance_m = 0.1;  // no contact
  Simulation sim(model(), s);
  const Eigen::Vector3d com0 = sim.truth().com_m;
  JointCommand c = hold();
  double v_max = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double sway = 0.1 * std::sin(2.0 * M_PI * k * kControlPeriod_s);
    for (int a = 0; a < 12; ++a) c.q_des_rad[static_cast<std::size_t>(a)] = half_sitting_posture()[static_cast<std::size_t>(a)] + ((a % 2) ? sway : -sway);
    sim.step(c);
    v_max = std::max(v_max, sim.truth().com_velocity_m_s.norm());
    ASSERT_EQ(sim.truth().contact_count[0] + sim.truth().contact_count[1], 0);
  }
  EXPECT_LT(v_max, 1e-6);
  EXPECT_LT((sim.truth().com_m - com0).norm(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Steppers, StepperWithoutGravity, ::testing::Values("world_step", "tree_step"));

// The step-part profile (bench_sim) counts every physics step and each standing sole's four
// contact points, and leaves the simulated motion as it is without it.
TEST(StepPartCost, CountsEveryPhysicsStepAndDoesNotChangeTheMotion) {
  SimSetup plain = standing_setup(UpperBody::kLocked);
  SimSetup profiled = plain;
  profiled.profile_step_parts = true;
  Simulation a(model(), plain), b(model(), profiled);
  for (int k = 0; k < 40; ++k) {
    const SensorFrame& fa = a.step(hold());
    const SensorFrame& fb = b.step(hold());
    ASSERT_EQ(fa.q_rad, fb.q_rad);
  }
  EXPECT_EQ(a.step_part_cost().physics_steps, 0u);
  const StepPartCost& c = b.step_part_cost();
  EXPECT_EQ(c.physics_steps, 40u * static_cast<std::uint64_t>(b.physics_steps_per_tick()));
  EXPECT_EQ(c.contact_points, 8u * c.physics_steps);
  EXPECT_GT(c.solver_s, 0.0);
  EXPECT_GT(c.collision_s, 0.0);
  EXPECT_GT(c.sampling_s, 0.0);
}

// The InputError a simulation built from `s` throws ("" when it builds).
std::string construction_error(const SimSetup& s) {
  try {
    Simulation sim(model(), s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BadInput, InvalidParametersAreRejectedWithTheirKey) {
  SimSetup s = standing_setup(UpperBody::kLocked);
  s.params.physics_step_s = 0.003;  // 5 ms is not a multiple
  EXPECT_NE(construction_error(s).find("sim.physics_step_s"), std::string::npos) << construction_error(s);
  s = standing_setup(UpperBody::kLocked);
  s.params.stepper = "euler";
  EXPECT_THROW(Simulation(model(), s), InputError);
  // The friction pyramid solved exactly is the tree stepper's only, with the rigid foot.
  s = standing_setup(UpperBody::kLocked);
  s.params.stepper = "tree_step";
  s.params.contact.friction_bound = "pyramid";
  s.params.foot_compliance.enabled = true;
  EXPECT_NE(construction_error(s).find("sim.foot_compliance.enabled = true"), std::string::npos) << construction_error(s);
  s = standing_setup(UpperBody::kLocked);
  s.params.stepper = "world_step";
  s.params.contact.friction_bound = "pyramid";
  EXPECT_NE(construction_error(s).find("sim.contact.friction_bound = pyramid"), std::string::npos) << construction_error(s);
  s.params.stepper = "tree_step";
  EXPECT_EQ(construction_error(s), "");
}

}  // namespace
}  // namespace biped::sim
