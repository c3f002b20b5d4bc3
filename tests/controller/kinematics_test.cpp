// Kinematics against an independent implementation (orocos KDL, tree built by kdl_parser from
// the same URDF text), plus IK/COM round trips and a heap-allocation count.
#include "controller/kinematics.h"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <memory>
#include <cstdlib>
#include <fstream>
#include <map>
#include <new>
#include <random>
#include <sstream>
#include <string>

#include "base/input_error.h"
#include "robot/urdf_loader.h"

#include "tests/support/alloc_counter.h"

namespace {
using biped::test::g_allocations;
using biped::test::g_counting;
}  // namespace


namespace biped::controller {
namespace {

const char* const kHrp2 = BIPED_SOURCE_DIR "/data/hrp2/hrp2.urdf";
const char* const kTestBiped = BIPED_SOURCE_DIR "/tests/controller/data/test_biped.urdf";

/// A KDL tree of the model. KDL drops the inertia of the tree's root link, so the URDF is given a
/// massless base link rigidly holding the waist at identity; the waist becomes a segment.
struct KdlModel {
  KDL::Tree tree;
  std::map<std::string, unsigned> q_nr;  // joint name -> index in KDL joint arrays
  KDL::JntArray q;

  explicit KdlModel(const std::string& xml) {
    std::string x = xml;
    const std::size_t end = x.rfind("</robot>");
    x.insert(end,
             "  <link name=\"KDL_BASE\"/>\n  <joint name=\"KDL_BASE_FIXED\" type=\"fixed\">\n"
             "    <parent link=\"KDL_BASE\"/><child link=\"WAIST\"/>\n  </joint>\n");
    if (!kdl_parser::treeFromString(x, tree)) throw std::runtime_error("kdl_parser failed");
    for (const auto& kv : tree.getSegments()) {
      const KDL::Segment& s = GetTreeElementSegment(kv.second);
      if (s.getJoint().getType() != KDL::Joint::None) q_nr[s.getJoint().getName()] = GetTreeElementQNr(kv.second);
    }
    q = KDL::JntArray(tree.getNrOfJoints());
  }
  void set(const JointAngles& angles) {
    for (int a = 0; a < kNumJoints; ++a) q(q_nr.at(kJointNames[static_cast<std::size_t>(a)])) = angles[static_cast<std::size_t>(a)];
  }
};

Eigen::Isometry3d to_eigen(const KDL::Frame& f) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    X.translation()(r) = f.p(r);
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = f.M(r, c);
  }
  return X;
}

double pose_error(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  return std::max((A.translation() - B.translation()).cwiseAbs().maxCoeff(),
                  (A.linear() - B.linear()).cwiseAbs().maxCoeff());
}

double rotation_angle(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle(); }

Eigen::Isometry3d random_pose(std::mt19937& rng, double translation_m, double angle_rad) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = translation_m * Eigen::Vector3d(u(rng), u(rng), u(rng));
  const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  X.linear() = Eigen::AngleAxisd(angle_rad * u(rng), axis).toRotationMatrix();
  return X;
}

JointAngles random_posture(const Kinematics& kin, std::mt19937& rng) {
  JointAngles q{};
  for (int a = 0; a < kNumJoints; ++a) {
    const std::size_t i = static_cast<std::size_t>(a);
    std::uniform_real_distribution<double> u(kin.lower_limits_rad()[i], kin.upper_limits_rad()[i]);
    q[i] = u(rng);
  }
  return q;
}

/// Leg angles away from singularities (knee bent) and within the limits.
LegAngles random_leg(const Kinematics& kin, int foot, std::mt19937& rng) {
  const double lo[6] = {-0.4, -0.25, -1.0, 0.35, -0.8, -0.25};
  const double hi[6] = {0.4, 0.25, 0.2, 1.8, 0.3, 0.25};
  const int first = foot == kRight ? JointIndex::kRightLeg : JointIndex::kLeftLeg;
  LegAngles q{};
  for (int i = 0; i < 6; ++i) {
    const std::size_t a = static_cast<std::size_t>(first + i);
    const double l = std::max(lo[i], kin.lower_limits_rad()[a] + 0.02);
    const double h = std::min(hi[i], kin.upper_limits_rad()[a] - 0.02);
    std::uniform_real_distribution<double> u(l, h);
    q[static_cast<std::size_t>(i)] = u(rng);
  }
  return q;
}

class KinematicsTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    model_ = load_urdf_file(GetParam());
    kin_ = std::make_unique<Kinematics>(model_);
    kdl_ = std::make_unique<KdlModel>(model_.urdf_xml);
  }
  RobotModel model_;
  std::unique_ptr<Kinematics> kin_;
  std::unique_ptr<KdlModel> kdl_;
};

TEST_P(KinematicsTest, ForwardKinematicsMatchesKdlTree) {
  const Kinematics& kin = *kin_;
  KDL::TreeFkSolverPos_recursive fk(kdl_->tree);
  KinematicsState st = kin.make_state();
  KinematicsState st_moved = kin.make_state();
  std::mt19937 rng(12345);
  double worst = 0.0;
  int compared = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const JointAngles q = random_posture(kin, rng);
    const Eigen::Isometry3d X_WB = random_pose(rng, 1.0, 3.0);
    kin.forward(Eigen::Isometry3d::Identity(), q, st);
    kin.forward(X_WB, q, st_moved);
    kdl_->set(q);
    auto check = [&](const std::string& name, const Eigen::Isometry3d& mine, const Eigen::Isometry3d& mine_moved) {
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(kdl_->q, f, name), 0) << name;
      const Eigen::Isometry3d ref = to_eigen(f);
      const double e = std::max(pose_error(mine, ref), pose_error(mine_moved, X_WB * ref));
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-9) << name << " trial " << trial;
      ++compared;
    };
    for (int l = 0; l < kin.num_links(); ++l) check(kin.link_name(l), kin.link_pose(st, l), kin.link_pose(st_moved, l));
    for (int f = 0; f < kin.num_frames(); ++f) {
      check(kin.frame_name(f), kin.frame_pose(st, f), kin.frame_pose(st_moved, f));
      EXPECT_LT(pose_error(kin.frame_in_waist(f, q), kin.frame_pose(st, f)), 1e-12) << kin.frame_name(f);
    }
  }
  EXPECT_EQ(compared, 50 * (kin.num_links() + kin.num_frames()));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", worst);
  RecordProperty("worst_pose_error", buf);
}

TEST_P(KinematicsTest, LegChainsAndJacobiansMatchKdlChain) {
  const Kinematics& kin = *kin_;
  std::mt19937 rng(777);
  for (int foot = 0; foot < 2; ++foot) {
    KDL::Chain chain;
    ASSERT_TRUE(kdl_->tree.getChain("WAIST", foot == kRight ? "R_SOLE" : "L_SOLE", chain));
    ASSERT_EQ(chain.getNrOfJoints(), 6u);
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::ChainJntToJacSolver jac(chain);
    KDL::Chain ft_chain;
    ASSERT_TRUE(kdl_->tree.getChain("WAIST", foot == kRight ? "R_ANKLE_FT" : "L_ANKLE_FT", ft_chain));
    KDL::ChainFkSolverPos_recursive fk_ft(ft_chain);
    for (int trial = 0; trial < 50; ++trial) {
      const LegAngles ql = random_leg(kin, foot, rng);
      KDL::JntArray qk(6);
      for (unsigned i = 0; i < 6; ++i) qk(i) = ql[i];
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(qk, f), 0);
      EXPECT_LT(pose_error(kin.sole_in_waist(foot, ql), to_eigen(f)), 1e-9);
      ASSERT_GE(fk_ft.JntToCart(qk, f), 0);
      EXPECT_LT(pose_error(kin.ankle_ft_in_waist(foot, ql), to_eigen(f)), 1e-9);
      KDL::Jacobian Jk(6);
      ASSERT_GE(jac.JntToJac(qk, Jk), 0);
      const LegJacobian J = kin.leg_jacobian_in_waist(foot, ql);
      EXPECT_LT((J - Jk.data).cwiseAbs().maxCoeff(), 1e-9) << "foot " << foot << "\n" << J << "\n" << Jk.data;
      // In world axes: the waist-frame Jacobian with its rows rotated into world.
      const Eigen::Isometry3d X_WB = random_pose(rng, 0.5, 1.0);
      LegJacobian Jw_ref;
      Jw_ref.topRows<3>() = X_WB.linear() * Jk.data.topRows<3>();
      Jw_ref.bottomRows<3>() = X_WB.linear() * Jk.data.bottomRows<3>();
      EXPECT_LT((kin.leg_jacobian(foot, X_WB, ql) - Jw_ref).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST_P(KinematicsTest, CentreOfMassMatchesKdlSegments) {
  const Kinematics& kin = *kin_;
  KDL::TreeFkSolverPos_recursive fk(kdl_->tree);
  KinematicsState st = kin.make_state();
  std::mt19937 rng(99);
  for (int trial = 0; trial < 50; ++trial) {
    const JointAngles q = random_posture(kin, rng);
    const Eigen::Isometry3d X_WB = random_pose(rng, 1.0, 3.0);
    kin.forward(X_WB, q, st);
    kdl_->set(q);
    double m = 0.0;
    Eigen::Vector3d mc = Eigen::Vector3d::Zero();
    for (const auto& kv : kdl_->tree.getSegments()) {
      const KDL::RigidBodyInertia& I = GetTreeElementSegment(kv.second).getInertia();
      if (I.getMass() == 0.0) continue;
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(kdl_->q, f, kv.first), 0);
      const KDL::Vector c = f * I.getCOG();
      m += I.getMass();
      mc += I.getMass() * Eigen::Vector3d(c.x(), c.y(), c.z());
    }
    const Eigen::Vector3d com_ref = X_WB * (mc / m);
    EXPECT_NEAR(st.mass_kg, m, 1e-9);
    EXPECT_NEAR(kin.total_mass_kg(), m, 1e-9);
    EXPECT_LT((st.com_W - com_ref).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
  }
}

TEST_P(KinematicsTest, LegIkReproducesRandomReachableTargets) {
  const Kinematics& kin = *kin_;
  KinematicsState st = kin.make_state();
  std::mt19937 rng(2024);
  const JointAngles q_half = half_sitting_posture();
  int worst_iterations = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int foot = trial % 2;
    JointAngles q_goal = q_half;
    Kinematics::set_leg(foot, random_leg(kin, foot, rng), q_goal);
    const Eigen::Isometry3d X_WB = random_pose(rng, 1.0, 1.0);
    kin.forward(X_WB, q_goal, st);
    const Eigen::Isometry3d X_WS = kin.frame_pose(st, kin.sole_frame(foot));

    LegAngles q_sol{};
    const LegIkStatus s = kin.solve_leg_ik(foot, X_WB, X_WS, Kinematics::leg_of(foot, q_half), q_sol);
    EXPECT_TRUE(s.converged) << "trial " << trial << " residual " << s.position_residual_m << " m, "
                             << s.rotation_residual_rad << " rad after " << s.iterations;
    EXPECT_FALSE(s.unreachable);
    worst_iterations = std::max(worst_iterations, s.iterations);
    // Check with the whole-body forward kinematics, not the solver's own chain.
    JointAngles q_check = q_half;
    Kinematics::set_leg(foot, q_sol, q_check);
    kin.forward(X_WB, q_check, st);
    const Eigen::Isometry3d& X = kin.frame_pose(st, kin.sole_frame(foot));
    EXPECT_LT((X.translation() - X_WS.translation()).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT(rotation_angle(X.linear().transpose() * X_WS.linear()), 1e-9) << "trial " << trial;
    EXPECT_NEAR(s.position_residual_m, (X.translation() - X_WS.translation()).norm(), 1e-12);
  }
  RecordProperty("worst_iterations", worst_iterations);
  EXPECT_LT(worst_iterations, LegIkOptions{}.max_iterations);
}

TEST_P(KinematicsTest, LegIkReportsUnreachableTarget) {
  const Kinematics& kin = *kin_;
  KinematicsState st = kin.make_state();
  const JointAngles q_half = half_sitting_posture();
  kin.forward(Eigen::Isometry3d::Identity(), q_half, st);
  for (int foot = 0; foot < 2; ++foot) {
    const int hip_link = kin.link_index(foot == kRight ? "R_HIP_Y_LINK" : "L_HIP_Y_LINK");
    ASSERT_GE(hip_link, 0);
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = kin.link_pose(st, hip_link).translation() - Eigen::Vector3d(0.0, 0.0, 2.0);
    LegAngles q_sol{};
    const LegIkStatus s = kin.solve_leg_ik(foot, Eigen::Isometry3d::Identity(), target,
                                           Kinematics::leg_of(foot, q_half), q_sol);
    EXPECT_TRUE(s.unreachable);
    EXPECT_FALSE(s.converged);
    EXPECT_GT(s.position_residual_m, 1.0);
    EXPECT_EQ(s.iterations, LegIkOptions{}.max_iterations);
    for (double v : q_sol) EXPECT_TRUE(std::isfinite(v));
    // The reachable neighbour of the same target is not flagged.
    const Eigen::Isometry3d X_WS = kin.frame_pose(st, kin.sole_frame(foot));
    EXPECT_FALSE(kin.solve_leg_ik(foot, Eigen::Isometry3d::Identity(), X_WS, Kinematics::leg_of(foot, q_half), q_sol)
                     .unreachable);
  }
}

TEST_P(KinematicsTest, LegIkReportsJointBeyondLimitUnclipped) {
  const Kinematics& kin = *kin_;
  KinematicsState st = kin.make_state();
  const JointAngles q_half = half_sitting_posture();
  for (int foot = 0; foot < 2; ++foot) {
    const int yaw = foot == kRight ? JointIndex::kRightLeg : JointIndex::kLeftLeg;
    JointAngles q_goal = q_half;
    q_goal[static_cast<std::size_t>(yaw)] = kin.upper_limits_rad()[static_cast<std::size_t>(yaw)] + 0.15;
    kin.forward(Eigen::Isometry3d::Identity(), q_goal, st);
    const Eigen::Isometry3d X_WS = kin.frame_pose(st, kin.sole_frame(foot));
    LegAngles q_sol{};
    const LegIkStatus s =
        kin.solve_leg_ik(foot, Eigen::Isometry3d::Identity(), X_WS, Kinematics::leg_of(foot, q_half), q_sol);
    EXPECT_TRUE(s.converged);
    EXPECT_TRUE(s.limit_hit);
    EXPECT_EQ(s.limit_joint, yaw) << kJointNames[static_cast<std::size_t>(yaw)];
    EXPECT_EQ(s.limit_mask, 1u);
    EXPECT_NEAR(q_sol[0], q_goal[static_cast<std::size_t>(yaw)], 1e-9);  // not clipped
    // The separate clamp helper does the clipping.
    LegAngles q_clamped = q_sol;
    EXPECT_EQ(kin.clamp_leg(foot, q_clamped), 1u);
    EXPECT_EQ(q_clamped[0], kin.upper_limits_rad()[static_cast<std::size_t>(yaw)]);
    for (int i = 1; i < 6; ++i) EXPECT_EQ(q_clamped[static_cast<std::size_t>(i)], q_sol[static_cast<std::size_t>(i)]);
    EXPECT_EQ(kin.leg_limit_mask(foot, q_clamped), 0u);
    JointAngles q_all = q_goal;
    EXPECT_EQ(kin.clamp_all(q_all), 1);
    // Within limits: nothing flagged.
    const LegIkStatus ok = kin.solve_leg_ik(foot, Eigen::Isometry3d::Identity(),
                                            [&] {
                                              kin.forward(Eigen::Isometry3d::Identity(), q_half, st);
                                              return kin.frame_pose(st, kin.sole_frame(foot));
                                            }(),
                                            Kinematics::leg_of(foot, q_goal), q_sol);
    EXPECT_TRUE(ok.converged);
    EXPECT_FALSE(ok.limit_hit);
    EXPECT_EQ(ok.limit_joint, -1);
  }
}

// clamp_to_limits: a sole target 3 cm beyond the straight leg gives the straight leg itself
// (knee held at its limit, every angle within limits, residual the 3 cm), where the unclamped
// solver is free to leave the limits; on reachable targets inside the limits both agree.
// HRP-2's knee stops at 0 (straight); the test biped's allows -0.05 rad.
TEST(KinematicsHrp2, LegIkClampedToLimitsGivesTheStraightLegForAnOutOfReachTarget) {
  const RobotModel model = load_urdf_file(kHrp2);
  const Kinematics kin(model);
  KinematicsState st = kin.make_state();
  LegIkOptions clamped;
  clamped.clamp_to_limits = true;
  for (int foot = 0; foot < 2; ++foot) {
    const int first = foot == kRight ? JointIndex::kRightLeg : JointIndex::kLeftLeg;
    const int knee = first + 3;
    // The leg straight down (all leg angles 0: the knee at its lower limit 0).
    ASSERT_EQ(kin.lower_limits_rad()[static_cast<std::size_t>(knee)], 0.0);
    JointAngles q_straight = half_sitting_posture();
    for (int i = 0; i < 6; ++i) q_straight[static_cast<std::size_t>(first + i)] = 0.0;
    kin.forward(Eigen::Isometry3d::Identity(), q_straight, st);
    const Eigen::Isometry3d X_straight = kin.frame_pose(st, kin.sole_frame(foot));
    Eigen::Isometry3d target = X_straight;
    target.translation().z() -= 0.03;
    const LegAngles q_init = Kinematics::leg_of(foot, half_sitting_posture());
    LegAngles q_sol{};
    const LegIkStatus s = kin.solve_leg_ik(foot, Eigen::Isometry3d::Identity(), target, q_init, q_sol, clamped);
    EXPECT_FALSE(s.converged);
    EXPECT_TRUE(s.limit_hit);
    EXPECT_EQ(s.limit_joint, knee) << kJointNames[static_cast<std::size_t>(s.limit_joint < 0 ? 0 : s.limit_joint)];
    EXPECT_EQ(kin.leg_limit_mask(foot, q_sol), 0u);  // the returned angles are within the limits
    EXPECT_EQ(q_sol[3], 0.0);
    EXPECT_NEAR(s.position_residual_m, 0.03, 1e-4);
    JointAngles q_all = q_straight;
    Kinematics::set_leg(foot, q_sol, q_all);
    kin.forward(Eigen::Isometry3d::Identity(), q_all, st);
    EXPECT_LT((kin.frame_pose(st, kin.sole_frame(foot)).translation() - X_straight.translation()).norm(), 1e-4);
    // Unclamped, the same solve leaves the limits (the knee bends backwards through the
    // singularity) or at least ends no closer to the target.
    LegAngles q_free{};
    const LegIkStatus f = kin.solve_leg_ik(foot, Eigen::Isometry3d::Identity(), target, q_init, q_free);
    EXPECT_TRUE(f.limit_hit || f.position_residual_m >= s.position_residual_m - 1e-6);
    // Reachable targets well inside the limits: the clamped solve finds the same angles.
    std::mt19937 rng(7 + static_cast<unsigned>(foot));
    int compared = 0;
    for (int k = 0; k < 20; ++k) {
      const LegAngles q_goal = random_leg(kin, foot, rng);
      JointAngles q_g = half_sitting_posture();
      Kinematics::set_leg(foot, q_goal, q_g);
      kin.forward(Eigen::Isometry3d::Identity(), q_g, st);
      const Eigen::Isometry3d X_WS = kin.frame_pose(st, kin.sole_frame(foot));
      LegAngles a{}, b{};
      const LegIkStatus sa = kin.solve_leg_ik(foot, Eigen::Isometry3d::Identity(), X_WS, q_init, a);
      const LegIkStatus sb = kin.solve_leg_ik(foot, Eigen::Isometry3d::Identity(), X_WS, q_init, b, clamped);
      ASSERT_TRUE(sa.converged);
      if (sa.limit_hit) continue;  // another branch of the solution, beyond a limit
      ++compared;
      EXPECT_TRUE(sb.converged) << "target " << k;
      EXPECT_FALSE(sb.limit_hit) << "target " << k;
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(a[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(i)], 1e-8) << "target " << k;
    }
    EXPECT_GE(compared, 15) << "most random targets inside the limits are solved inside them";
  }
}

/// The outcome of a leg solve reduced to what callers act on.
void expect_same_flags(const LegIkStatus& a, const LegIkStatus& b, const std::string& what) {
  EXPECT_EQ(a.converged, b.converged) << what;
  EXPECT_EQ(a.unreachable, b.unreachable) << what;
  EXPECT_EQ(a.limit_hit, b.limit_hit) << what;
  EXPECT_EQ(a.limit_mask, b.limit_mask) << what;
  EXPECT_EQ(a.limit_joint, b.limit_joint) << what;
}

// The closed-form leg IK against forward kinematics and against the Newton solver started from a
// posture away from the solution, on random reachable targets of both legs with the hip yaw
// turned both ways (the yaw axis is offset from the hip point, so the yaw iteration is exercised).
TEST(KinematicsHrp2, AnalyticLegIkMatchesForwardKinematicsAndNewton) {
  const RobotModel model = load_urdf_file(kHrp2);
  const Kinematics kin(model);
  ASSERT_TRUE(kin.has_analytic_leg_ik(kRight));
  ASSERT_TRUE(kin.has_analytic_leg_ik(kLeft));
  KinematicsState st = kin.make_state();
  LegIkOptions newton;
  newton.analytic_start = false;
  std::mt19937 rng(31);
  double worst_pose = 0.0, worst_angle = 0.0;
  int nonzero_yaw = 0, newton_steps = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int foot = trial % 2;
    const LegAngles q_goal = random_leg(kin, foot, rng);
    nonzero_yaw += std::abs(q_goal[0]) > 0.05 ? 1 : 0;
    const Eigen::Isometry3d X_BS = kin.sole_in_waist(foot, q_goal);
    // Seeded with the half-sitting leg (yaw 0) and with the goal's yaw off by 0.3 rad.
    LegAngles seed = Kinematics::leg_of(foot, half_sitting_posture());
    if (trial % 4 >= 2) seed[0] = q_goal[0] + 0.3;
    const LegAngles q = kin.analytic_leg_ik(foot, X_BS, seed);
    const Eigen::Isometry3d X = kin.sole_in_waist(foot, q);
    worst_pose = std::max(worst_pose, pose_error(X, X_BS));
    for (int i = 0; i < 6; ++i) worst_angle = std::max(worst_angle, std::abs(q[static_cast<std::size_t>(i)] - q_goal[static_cast<std::size_t>(i)]));
    // The same target through the whole-body forward kinematics and a moved waist.
    const Eigen::Isometry3d X_WB = random_pose(rng, 1.0, 1.0);
    JointAngles q_all = half_sitting_posture();
    Kinematics::set_leg(foot, q_goal, q_all);
    kin.forward(X_WB, q_all, st);
    const Eigen::Isometry3d X_WS = kin.frame_pose(st, kin.sole_frame(foot));
    LegAngles a{}, b{};
    const LegIkStatus sa = kin.solve_leg_ik(foot, X_WB, X_WS, Kinematics::leg_of(foot, half_sitting_posture()), a);
    const LegIkStatus sb = kin.solve_leg_ik(foot, X_WB, X_WS, Kinematics::leg_of(foot, half_sitting_posture()), b, newton);
    ASSERT_TRUE(sa.converged) << "trial " << trial;
    ASSERT_TRUE(sb.converged) << "trial " << trial;
    newton_steps += sa.iterations;
    expect_same_flags(sa, sb, "trial " + std::to_string(trial));
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(a[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(i)], 1e-9) << "trial " << trial;
  }
  EXPECT_LT(worst_pose, 1e-12);
  EXPECT_LT(worst_angle, 1e-9);
  EXPECT_GT(nonzero_yaw, 200);
  // Started from the closed form, Newton finds itself converged at once.
  EXPECT_EQ(newton_steps, 0);
}

// Unreachable targets, targets beyond the joint limits and targets the clamped solver holds at a
// limit give the same status flags whether Newton starts from the closed form or from q_init
// (targets out of the leg's reach take the same path; clamped, the closed form may lead to a
// closer local optimum).
TEST(KinematicsHrp2, AnalyticStartKeepsTheStatusFlags) {
  const RobotModel model = load_urdf_file(kHrp2);
  const Kinematics kin(model);
  KinematicsState st = kin.make_state();
  LegIkOptions clamped;
  clamped.clamp_to_limits = true;
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int flagged = 0, clamped_better = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int foot = trial % 2;
    const int first = foot == kRight ? JointIndex::kRightLeg : JointIndex::kLeftLeg;
    JointAngles q_goal = half_sitting_posture();
    LegAngles leg = random_leg(kin, foot, rng);
    const int kind = (trial / 2) % 4;
    if (kind == 1) {  // one joint beyond its limit by up to 0.2 rad (the knee not: that is a branch)
      const int j = std::array<int, 5>{0, 1, 2, 4, 5}[static_cast<std::size_t>(trial / 8 % 5)];
      const std::size_t a = static_cast<std::size_t>(first + j);
      leg[static_cast<std::size_t>(j)] = (u(rng) > 0 ? kin.upper_limits_rad()[a] + 0.02 + 0.18 * std::abs(u(rng))
                                                     : kin.lower_limits_rad()[a] - 0.02 - 0.18 * std::abs(u(rng)));
    }
    Kinematics::set_leg(foot, leg, q_goal);
    kin.forward(Eigen::Isometry3d::Identity(), q_goal, st);
    Eigen::Isometry3d target = kin.frame_pose(st, kin.sole_frame(foot));
    if (kind == 2) {  // straight leg pushed out of reach by 1 to 50 mm
      JointAngles q_straight = half_sitting_posture();
      for (int i = 0; i < 6; ++i) q_straight[static_cast<std::size_t>(first + i)] = i == 0 ? 0.2 * u(rng) : 0.0;
      kin.forward(Eigen::Isometry3d::Identity(), q_straight, st);
      target = kin.frame_pose(st, kin.sole_frame(foot));
      target.translation().z() -= 0.001 + 0.049 * std::abs(u(rng));
    } else if (kind == 3) {  // far out of reach
      target.translation() += Eigen::Vector3d(0.0, 0.0, -1.0 - std::abs(u(rng)));
    }
    const LegAngles q_init = Kinematics::leg_of(foot, half_sitting_posture());
    for (const bool clamp : {false, true}) {
      LegIkOptions with = clamp ? clamped : LegIkOptions{};
      LegIkOptions without = with;
      without.analytic_start = false;
      LegAngles a{}, b{};
      const LegIkStatus sa = kin.solve_leg_ik(foot, Eigen::Isometry3d::Identity(), target, q_init, a, with);
      const LegIkStatus sb = kin.solve_leg_ik(foot, Eigen::Isometry3d::Identity(), target, q_init, b, without);
      const std::string what = "trial " + std::to_string(trial) + " kind " + std::to_string(kind) + (clamp ? " clamped" : "");
      flagged += (sa.limit_hit || sa.unreachable || !sa.converged) ? 1 : 0;
      // Held at the limits, the clamped solver stops at a local optimum that depends on where it
      // starts: from the closed form it may end closer to the target, with fewer joints held.
      const bool better = clamp && !sa.converged && sa.position_residual_m < sb.position_residual_m - 1e-6 &&
                          (sa.limit_mask & ~sb.limit_mask) == 0;
      if (better) {
        ++clamped_better;
        continue;
      }
      expect_same_flags(sa, sb, what);
      if (sa.converged && sb.converged) {
        for (int i = 0; i < 6; ++i) EXPECT_NEAR(a[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(i)], 1e-9) << what;
      } else {
        EXPECT_NEAR(sa.position_residual_m, sb.position_residual_m, 1e-6) << what;
      }
    }
  }
  EXPECT_GT(flagged, 150);
  EXPECT_LE(clamped_better, 4);
  RecordProperty("clamped_closer_from_the_closed_form", clamped_better);
}

// A leg whose knee axis is off the hip-ankle line (the right knee moved 2 cm forward) has no
// closed form: that leg falls back to Newton from q_init (bit-identical results with and without
// analytic_start), the other leg keeps it. The test biped's legs (tilted yaw axis, offset knee)
// fall back too.
TEST(KinematicsModel, LegOfAnotherStructureFallsBackToNewton) {
  std::ifstream in(kHrp2);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::size_t knee = xml.find("<joint name=\"R_KNEE\"");
  ASSERT_NE(knee, std::string::npos);
  const std::string origin = "<origin xyz=\"0 0 -0.3\"";
  const std::size_t at = xml.find(origin, knee);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, origin.size(), "<origin xyz=\"0.02 0 -0.3\"");
  const std::string path = ::testing::TempDir() + "/hrp2_offset_knee.urdf";
  std::ofstream(path) << xml;
  const RobotModel model = load_urdf_file(path);
  const Kinematics kin(model);
  EXPECT_FALSE(kin.has_analytic_leg_ik(kRight));
  EXPECT_TRUE(kin.has_analytic_leg_ik(kLeft));
  const Kinematics test_biped(load_urdf_file(kTestBiped));
  EXPECT_FALSE(test_biped.has_analytic_leg_ik(kRight));
  EXPECT_FALSE(test_biped.has_analytic_leg_ik(kLeft));

  LegIkOptions newton;
  newton.analytic_start = false;
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int foot = trial % 2;
    const LegAngles q_goal = random_leg(kin, foot, rng);
    const Eigen::Isometry3d X_BS = kin.sole_in_waist(foot, q_goal);
    const LegAngles q_init = Kinematics::leg_of(foot, half_sitting_posture());
    LegAngles a{}, b{};
    const LegIkStatus sa = kin.solve_leg_ik(foot, Eigen::Isometry3d::Identity(), X_BS, q_init, a);
    const LegIkStatus sb = kin.solve_leg_ik(foot, Eigen::Isometry3d::Identity(), X_BS, q_init, b, newton);
    EXPECT_TRUE(sa.converged) << "trial " << trial;
    EXPECT_LT(pose_error(kin.sole_in_waist(foot, a), X_BS), 1e-9) << "trial " << trial;
    if (foot == kRight) {
      EXPECT_EQ(a, b) << "trial " << trial;
      EXPECT_EQ(sa.iterations, sb.iterations) << "trial " << trial;
      EXPECT_GT(sa.iterations, 0) << "trial " << trial;
    } else {
      EXPECT_EQ(sa.iterations, 0) << "trial " << trial;
    }
  }
}

// leg_extension is the hip-to-ankle distance over a fixed reach: the ratio between two poses is
// the ratio of the distances forward kinematics gives, and the straight leg is just below 1.
TEST_P(KinematicsTest, LegExtensionIsTheHipToAnkleDistanceOverTheReach) {
  const Kinematics& kin = *kin_;
  KinematicsState st = kin.make_state();
  for (int foot = 0; foot < 2; ++foot) {
    const int first = foot == kRight ? JointIndex::kRightLeg : JointIndex::kLeftLeg;
    const int hip_link = kin.link_index(foot == kRight ? "R_HIP_Y_LINK" : "L_HIP_Y_LINK");
    ASSERT_GE(hip_link, 0);
    auto measure = [&](const JointAngles& q, double* distance) {
      kin.forward(Eigen::Isometry3d::Identity(), q, st);
      *distance = (kin.link_pose(st, kin.ankle_link(foot)).translation() - kin.link_pose(st, hip_link).translation()).norm();
      return kin.leg_extension(foot, Eigen::Isometry3d::Identity(), kin.frame_pose(st, kin.sole_frame(foot)));
    };
    JointAngles q_straight = half_sitting_posture();
    for (int i = 0; i < 6; ++i) q_straight[static_cast<std::size_t>(first + i)] = 0.0;
    double d_straight = 0.0, d_half = 0.0;
    const double e_straight = measure(q_straight, &d_straight);
    const double e_half = measure(half_sitting_posture(), &d_half);
    EXPECT_GT(e_straight, 0.9);
    EXPECT_LE(e_straight, 1.0);
    EXPECT_LT(e_half, e_straight);
    EXPECT_NEAR(e_half / e_straight, d_half / d_straight, 1e-12);
    // Independent of where the waist is: the same relative pose, the same extension.
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.translation() = Eigen::Vector3d(0.3, -0.2, 1.1);
    X_WB.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    kin.forward(X_WB, half_sitting_posture(), st);
    EXPECT_NEAR(kin.leg_extension(foot, X_WB, kin.frame_pose(st, kin.sole_frame(foot))), e_half, 1e-12);
  }
}

TEST_P(KinematicsTest, WaistForComPutsComOnTarget) {
  const Kinematics& kin = *kin_;
  KinematicsState st = kin.make_state();
  const JointAngles q_half = half_sitting_posture();
  kin.forward(Eigen::Isometry3d::Identity(), q_half, st);
  const Eigen::Isometry3d X_WS_r = kin.frame_pose(st, kin.sole_frame(kRight));
  const Eigen::Isometry3d X_WS_l = kin.frame_pose(st, kin.sole_frame(kLeft));
  const Eigen::Vector3d com0 = st.com_W;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int worst_iterations = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d com_des = com0 + Eigen::Vector3d(0.04 * u(rng), 0.05 * u(rng), -0.03 + 0.02 * u(rng));
    const Eigen::Matrix3d R_WB = Eigen::AngleAxisd(0.05 * u(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                                 Eigen::AngleAxisd(0.05 * u(rng), Eigen::Vector3d::UnitY()).toRotationMatrix();
    JointAngles q = q_half;
    q[JointIndex::kRightArm] += 0.3 * u(rng);  // upper body held at given angles
    q[JointIndex::kChest + 1] = std::clamp(0.1 * u(rng), kin.lower_limits_rad()[JointIndex::kChest + 1],
                                           kin.upper_limits_rad()[JointIndex::kChest + 1]);
    const JointAngles q_in = q;
    const WaistForComResult r =
        kin.solve_waist_for_com(com_des, R_WB, X_WS_r, X_WS_l, Eigen::Vector3d::Zero(), q, st);
    EXPECT_TRUE(r.converged) << "trial " << trial << " residual " << r.com_residual_m;
    EXPECT_LT(r.com_residual_m, 1e-6);
    EXPECT_LT(r.iterations, WaistForComOptions{}.max_iterations);
    worst_iterations = std::max(worst_iterations, r.iterations);
    for (int a = 12; a < kNumJoints; ++a) EXPECT_EQ(q[static_cast<std::size_t>(a)], q_in[static_cast<std::size_t>(a)]);
    // Independent check with a fresh forward pass.
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.linear() = R_WB;
    X_WB.translation() = r.waist_position_W;
    KinematicsState check = kin.make_state();
    kin.forward(X_WB, q, check);
    EXPECT_LT((check.com_W - com_des).norm(), 1e-6);
    EXPECT_LT(pose_error(kin.frame_pose(check, kin.sole_frame(kRight)), X_WS_r), 1e-9);
    EXPECT_LT(pose_error(kin.frame_pose(check, kin.sole_frame(kLeft)), X_WS_l), 1e-9);
    EXPECT_LT((r.com_W - check.com_W).norm(), 1e-12);
  }
  RecordProperty("worst_waist_iterations", worst_iterations);
}

// The waist step through the COM Jacobian reaches the posture the plain fixed-point iterations
// reach (to the COM tolerance), in fewer iterations; without forward_state the same angles and
// waist come out, and the COM from the legs' chains and the cached upper body is the one forward
// kinematics gives.
TEST_P(KinematicsTest, WaistForComJacobianStepAgreesWithFixedPoint) {
  const Kinematics& kin = *kin_;
  KinematicsState st = kin.make_state();
  const JointAngles q_half = half_sitting_posture();
  kin.forward(Eigen::Isometry3d::Identity(), q_half, st);
  const Eigen::Isometry3d X_WS_r = kin.frame_pose(st, kin.sole_frame(kRight));
  const Eigen::Isometry3d X_WS_l = kin.frame_pose(st, kin.sole_frame(kLeft));
  const Eigen::Vector3d com0 = st.com_W;
  WaistForComOptions fixed_point;
  fixed_point.com_jacobian = false;
  fixed_point.max_iterations = 200;
  WaistForComOptions no_state;
  no_state.forward_state = false;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int iterations_jacobian = 0, iterations_fixed = 0;
  KinematicsState scratch = kin.make_state();
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d com_des = com0 + Eigen::Vector3d(0.04 * u(rng), 0.05 * u(rng), -0.03 + 0.02 * u(rng));
    const Eigen::Matrix3d R_WB = Eigen::AngleAxisd(0.05 * u(rng), Eigen::Vector3d::UnitX()).toRotationMatrix() *
                                 Eigen::AngleAxisd(0.05 * u(rng), Eigen::Vector3d::UnitY()).toRotationMatrix();
    JointAngles q = q_half;
    q[JointIndex::kRightArm] += 0.3 * u(rng);
    JointAngles q_fp = q, q_ns = q;
    const WaistForComResult a = kin.solve_waist_for_com(com_des, R_WB, X_WS_r, X_WS_l, Eigen::Vector3d::Zero(), q, st);
    const WaistForComResult b =
        kin.solve_waist_for_com(com_des, R_WB, X_WS_r, X_WS_l, Eigen::Vector3d::Zero(), q_fp, st, fixed_point);
    const WaistForComResult c =
        kin.solve_waist_for_com(com_des, R_WB, X_WS_r, X_WS_l, Eigen::Vector3d::Zero(), q_ns, scratch, no_state);
    ASSERT_TRUE(a.converged) << "trial " << trial;
    ASSERT_TRUE(b.converged) << "trial " << trial;
    ASSERT_TRUE(c.converged) << "trial " << trial;
    iterations_jacobian += a.iterations;
    iterations_fixed += b.iterations;
    EXPECT_LT((a.waist_position_W - b.waist_position_W).norm(), 1e-6) << "trial " << trial;
    EXPECT_EQ(a.waist_position_W, c.waist_position_W) << "trial " << trial;
    EXPECT_EQ(q, q_ns) << "trial " << trial;
    EXPECT_LT((a.com_W - c.com_W).norm(), 1e-12) << "trial " << trial;
  }
  EXPECT_LT(iterations_jacobian, iterations_fixed);
  RecordProperty("waist_iterations_jacobian", iterations_jacobian);
  RecordProperty("waist_iterations_fixed_point", iterations_fixed);
}

TEST_P(KinematicsTest, NoHeapAllocationPerTick) {
  const Kinematics& kin = *kin_;
  KinematicsState st = kin.make_state();
  const JointAngles q_half = half_sitting_posture();
  kin.forward(Eigen::Isometry3d::Identity(), q_half, st);
  const Eigen::Isometry3d X_WS_r = kin.frame_pose(st, kin.sole_frame(kRight));
  const Eigen::Isometry3d X_WS_l = kin.frame_pose(st, kin.sole_frame(kLeft));
  const Eigen::Vector3d com_des = st.com_W + Eigen::Vector3d(0.01, -0.02, -0.01);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.003, 0.0, 0.01);
  JointAngles q = q_half;
  LegAngles q_leg{};
  double sink = 0.0;

  g_allocations = 0;
  g_counting = true;  // ---- marker: counting starts
  kin.forward(X_WB, q, st);
  sink += kin.frame_pose(st, kin.imu_frame()).translation().x() + st.com_W.z();
  sink += kin.frame_in_waist(kin.ankle_ft_frame(kRight), q).translation().z();
  sink += kin.sole_in_waist(kLeft, Kinematics::leg_of(kLeft, q)).translation().z();
  sink += kin.ankle_ft_in_waist(kLeft, Kinematics::leg_of(kLeft, q)).translation().z();
  sink += kin.leg_jacobian(kRight, X_WB, Kinematics::leg_of(kRight, q))(0, 0);
  const LegIkStatus s1 = kin.solve_leg_ik(kRight, X_WB, X_WS_r, Kinematics::leg_of(kRight, q_half), q_leg);
  const LegIkStatus s2 = kin.solve_leg_ik(kLeft, X_WB, X_WS_l, q);
  const WaistForComResult r = kin.solve_waist_for_com(com_des, Eigen::Matrix3d::Identity(), X_WS_r, X_WS_l,
                                                      Eigen::Vector3d::Zero(), q, st);
  LegAngles far = q_leg;
  far[3] = 5.0;
  sink += kin.clamp_leg(kRight, far) + kin.clamp_all(q);
  g_counting = false;  // ---- marker: counting ends
  const long n = g_allocations.load();

  EXPECT_EQ(n, 0) << "heap allocations in per-tick calls";
  EXPECT_TRUE(s1.converged);
  EXPECT_TRUE(s2.converged);
  EXPECT_TRUE(r.converged);
  EXPECT_TRUE(std::isfinite(sink));
  // The counter itself works.
  g_allocations = 0;
  g_counting = true;
  KinematicsState allocating = kin.make_state();
  g_counting = false;
  EXPECT_GT(g_allocations.load(), 0);
}

INSTANTIATE_TEST_SUITE_P(Models, KinematicsTest, ::testing::Values(kHrp2, kTestBiped),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           return std::string(info.index == 0 ? "hrp2" : "test_biped");
                         });

TEST(KinematicsHrp2, HalfSittingGeometry) {
  const RobotModel model = load_urdf_file(kHrp2);
  const Kinematics kin(model);
  KinematicsState st = kin.make_state();
  kin.forward(Eigen::Isometry3d::Identity(), half_sitting_posture(), st);
  double sole_z = 0.0;
  for (int foot = 0; foot < 2; ++foot) {
    const Eigen::Isometry3d& X_S = kin.frame_pose(st, kin.sole_frame(foot));
    const Eigen::Isometry3d& X_A = kin.link_pose(st, kin.ankle_link(foot));
    EXPECT_NEAR(X_A.translation().z() - X_S.translation().z(), 0.105, 1e-6) << foot_name(foot);
    // Half-sitting keeps the soles level.
    EXPECT_LT(rotation_angle(X_S.linear()), 1e-3) << foot_name(foot);
    sole_z += 0.5 * X_S.translation().z();
  }
  EXPECT_NEAR(kin.frame_pose(st, kin.sole_frame(kRight)).translation().z(),
              kin.frame_pose(st, kin.sole_frame(kLeft)).translation().z(), 1e-12);
  // With the soles on the floor (z = 0).
  const double waist_height_m = -sole_z;
  const double com_height_m = st.com_W.z() - sole_z;
  EXPECT_GE(waist_height_m, 0.64);
  EXPECT_LE(waist_height_m, 0.66);
  EXPECT_GE(com_height_m, 0.80);
  EXPECT_LE(com_height_m, 0.82);
  RecordProperty("waist_height_m", std::to_string(waist_height_m));
  RecordProperty("com_height_m", std::to_string(com_height_m));
  std::printf("half-sitting: waist %.4f m, COM %.4f m above the soles, mass %.2f kg\n", waist_height_m, com_height_m,
              st.mass_kg);
}

TEST(KinematicsModel, RejectsModelWithoutSole) {
  RobotModel model = load_urdf_file(kTestBiped);
  const int f = model.frame_index("L_SOLE");
  ASSERT_GE(f, 0);
  model.frames.erase(model.frames.begin() + f);
  try {
    const Kinematics kin(model);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("L_SOLE"), std::string::npos) << e.what();
  }
}

TEST(KinematicsModel, RejectsLegChainWithWrongJointOrder) {
  RobotModel model = load_urdf_file(kTestBiped);
  // Swap the actuated indices of the right hip roll and hip pitch joints.
  const int a = model.joint_of_actuated[1];
  const int b = model.joint_of_actuated[2];
  std::swap(model.joints[static_cast<std::size_t>(a)].actuated_index, model.joints[static_cast<std::size_t>(b)].actuated_index);
  EXPECT_THROW(Kinematics{model}, InputError);
}

TEST(KinematicsOptions, ValidateNamesTheField) {
  EXPECT_NO_THROW(LegIkOptions{}.validate());
  EXPECT_NO_THROW(WaistForComOptions{}.validate());
  LegIkOptions o;
  o.max_iterations = 0;
  try {
    o.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_iterations"), std::string::npos) << e.what();
  }
  o = LegIkOptions{};
  o.position_tolerance_m = 0.0;
  EXPECT_THROW(o.validate(), InputError);
  WaistForComOptions w;
  w.gain = 3.0;
  try {
    w.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gain"), std::string::npos) << e.what();
  }
  w = WaistForComOptions{};
  w.leg_ik.max_step_rad = -1.0;
  EXPECT_THROW(w.validate(), InputError);
}

// roll_pitch_of() inverts R = Ry(pitch) Rx(roll) and ignores a yaw applied on top.
TEST(RollPitchOf, RecoversRollAndPitchWhateverTheYaw) {
  for (double roll : {-0.3, 0.0, 0.05}) {
    for (double pitch : {-0.2, 0.0, 0.4}) {
      for (double yaw : {0.0, 1.2}) {
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
        const Eigen::Vector2d rp = roll_pitch_of(R);
        EXPECT_NEAR(rp.x(), roll, 1e-12) << roll << " " << pitch << " " << yaw;
        EXPECT_NEAR(rp.y(), pitch, 1e-12) << roll << " " << pitch << " " << yaw;
      }
    }
  }
}

}  // namespace
}  // namespace biped::controller
