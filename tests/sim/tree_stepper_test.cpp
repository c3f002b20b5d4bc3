// The tree stepper against dWorldStep on the same worlds: a hinged chain of boxes with motors,
// limits and contact points, stepped by both from the same state.
#include "sim/tree_stepper.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <vector>

namespace biped::sim {
namespace {

Eigen::Vector3d vec(const dReal* v) { return {v[0], v[1], v[2]}; }

// A chain of n boxes standing along z (the lowest first), joined by hinges about alternating x
// and y axes, each with a velocity motor; the lowest box may touch the ground at its 4 corners.
struct Chain {
  dWorldID world = nullptr;
  dJointGroupID contacts = nullptr;
  std::vector<dBodyID> bodies;
  std::vector<dJointID> hinges;
  std::vector<dJointFeedback> feedback;
  std::vector<dJointFeedback> contact_feedback;

  explicit Chain(int n, bool gravity = true) {
    world = dWorldCreate();
    contacts = dJointGroupCreate(0);
    dWorldSetGravity(world, 0, 0, gravity ? -9.81 : 0.0);
    dWorldSetContactSurfaceLayer(world, 0.0005);
    dWorldSetContactMaxCorrectingVel(world, 1.0);
    feedback.resize(static_cast<std::size_t>(n - 1));
    contact_feedback.resize(4);
    for (int i = 0; i < n; ++i) {
      dBodyID b = dBodyCreate(world);
      dMass m;
      dMassSetBoxTotal(&m, 5.0 - i, 0.1, 0.12, 0.3);
      dBodySetMass(b, &m);
      dBodySetPosition(b, 0, 0, 0.15 + 0.3 * i);
      dBodySetGyroscopicMode(b, 1);
      bodies.push_back(b);
    }
    for (int i = 1; i < n; ++i) {
      dJointID h = dJointCreateHinge(world, nullptr);
      dJointAttach(h, bodies[static_cast<std::size_t>(i - 1)], bodies[static_cast<std::size_t>(i)]);
      dJointSetHingeAnchor(h, 0, 0, 0.3 * i);
      if (i % 2) {
        dJointSetHingeAxis(h, 1, 0, 0);
      } else {
        dJointSetHingeAxis(h, 0, 1, 0);
      }
      dJointSetHingeParam(h, dParamLoStop, -0.5);
      dJointSetHingeParam(h, dParamHiStop, 0.5);
      dJointSetHingeParam(h, dParamFMax, 40.0);
      dJointSetFeedback(h, &feedback[static_cast<std::size_t>(i - 1)]);
      hinges.push_back(h);
    }
  }
  ~Chain() {
    dJointGroupDestroy(contacts);
    dWorldDestroy(world);
  }
  Chain(const Chain&) = delete;
  Chain& operator=(const Chain&) = delete;

  void set_motors(double t, double amplitude_rad_s = 0.8) {
    for (std::size_t i = 0; i < hinges.size(); ++i) {
      dJointSetHingeParam(hinges[i], dParamVel, amplitude_rad_s * std::sin(3.0 * t) * (i % 2 ? 1.0 : -0.6));
    }
  }
  // The lowest box's four bottom corners against the plane z = 0 (depth from its pose), normal +z.
  std::vector<TreeContact> ground_contacts(double mu) {
    std::vector<TreeContact> out;
    const dBodyID b = bodies[0];
    for (int c = 0; c < 4; ++c) {
      dVector3 p;
      dBodyGetRelPointPos(b, (c & 1) ? 0.05 : -0.05, (c & 2) ? 0.06 : -0.06, -0.15, p);
      TreeContact t;
      t.geom.pos[0] = p[0];
      t.geom.pos[1] = p[1];
      t.geom.pos[2] = p[2];
      t.geom.normal[0] = 0;
      t.geom.normal[1] = 0;
      t.geom.normal[2] = 1;
      t.geom.depth = -p[2];  // a corner above the ground keeps its row (depth < 0: no push-out)
      t.body = 0;
      t.mu = mu;
      t.soft_erp = 0.4;
      t.soft_cfm = 2e-5;
      t.feedback = &contact_feedback[static_cast<std::size_t>(out.size())];
      out.push_back(t);
    }
    return out;
  }
  // The same contacts as ODE contact joints.
  void make_contact_joints(const std::vector<TreeContact>& tcs) {
    for (const TreeContact& t : tcs) {
      dContact c{};
      c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c.surface.mu = t.mu;
      c.surface.soft_erp = t.soft_erp;
      c.surface.soft_cfm = t.soft_cfm;
      c.geom = t.geom;
      dJointID j = dJointCreateContact(world, contacts, &c);
      dJointAttach(j, bodies[0], nullptr);
      dJointSetFeedback(j, t.feedback);
    }
  }
  double kinetic_energy() const {
    double e = 0.0;
    for (dBodyID b : bodies) {
      dMass m;
      dBodyGetMass(b, &m);
      Eigen::Matrix3d I;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) I(i, j) = m.I[4 * i + j];
      }
      Eigen::Matrix3d R;
      const dReal* r = dBodyGetRotation(b);
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) R(i, j) = r[4 * i + j];
      }
      const Eigen::Vector3d v = vec(dBodyGetLinearVel(b)), w = vec(dBodyGetAngularVel(b));
      e += 0.5 * m.mass * v.squaredNorm() + 0.5 * w.dot(R * I * R.transpose() * w);
    }
    return e;
  }
  double max_anchor_error_m() const {
    double e = 0.0;
    for (dJointID h : hinges) {
      dVector3 a1, a2;
      dJointGetHingeAnchor(h, a1);
      dJointGetHingeAnchor2(h, a2);
      e = std::max(e, (vec(a1) - vec(a2)).norm());
    }
    return e;
  }
};

struct OdeInit {
  OdeInit() { dInitODE2(0); }
  ~OdeInit() { dCloseODE(); }
};

class TreeStepperTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { init_ = new OdeInit; }
  static void TearDownTestSuite() { delete init_; }
  static OdeInit* init_;
};
OdeInit* TreeStepperTest::init_ = nullptr;

// Largest difference of the bodies' positions (m) and velocities (m/s, rad/s) between two chains.
double max_state_difference(const Chain& a, const Chain& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    d = std::max(d, (vec(dBodyGetPosition(a.bodies[i])) - vec(dBodyGetPosition(b.bodies[i]))).cwiseAbs().maxCoeff());
    d = std::max(d, (vec(dBodyGetLinearVel(a.bodies[i])) - vec(dBodyGetLinearVel(b.bodies[i]))).cwiseAbs().maxCoeff());
    d = std::max(d, (vec(dBodyGetAngularVel(a.bodies[i])) - vec(dBodyGetAngularVel(b.bodies[i]))).cwiseAbs().maxCoeff());
  }
  return d;
}

void start_moving(Chain& c) {
  for (std::size_t i = 0; i < c.bodies.size(); ++i) {
    dBodySetAngularVel(c.bodies[i], 0.3 * static_cast<double>(i), -0.2, 0.1);
    dBodySetLinearVel(c.bodies[i], 0.05, 0.02 * static_cast<double>(i), 0.0);
  }
}

TEST_F(TreeStepperTest, OneStepOfAFreeChainEqualsDWorldStep) {
  Chain ode(5), tree(5);
  start_moving(ode);
  start_moving(tree);
  TreeStepper stepper(tree.world, tree.bodies, tree.hinges,
                      {&tree.feedback[0], &tree.feedback[1], &tree.feedback[2], &tree.feedback[3]});
  ode.set_motors(0.0);
  tree.set_motors(0.0);
  dWorldStep(ode.world, 0.001);
  stepper.solve(0.001, {});
  stepper.integrate(0.001);
  EXPECT_LT(max_state_difference(ode, tree), 1e-12);
  for (std::size_t i = 0; i < ode.feedback.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(ode.feedback[i].f1[k], tree.feedback[i].f1[k], 1e-8) << "hinge " << i;
      EXPECT_NEAR(ode.feedback[i].t2[k], tree.feedback[i].t2[k], 1e-8) << "hinge " << i;
    }
  }
}

// Sink the chain so that its lowest box rests on the ground (depth = the surface layer).
void rest_on_ground(Chain& c) {
  for (dBodyID b : c.bodies) {
    const dReal* p = dBodyGetPosition(b);
    dBodySetPosition(b, p[0], p[1], p[2] - 0.0005);
  }
}

// One step of both from the same state with the same contacts; returns the difference of the
// total contact force (N). (The split between the four corners of one box is an internal force
// that only the small CFM of the friction rows determines: solvers of the same LCP differ there
// by up to a tenth of a newton.)
double step_both(Chain& ode, Chain& tree, TreeStepper& stepper, double mu) {
  const std::vector<TreeContact> a = ode.ground_contacts(mu), b = tree.ground_contacts(mu);
  ode.make_contact_joints(a);
  dWorldStep(ode.world, 0.001);
  dJointGroupEmpty(ode.contacts);
  stepper.solve(0.001, b);
  stepper.integrate(0.001);
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < a.size(); ++i) d += vec(ode.contact_feedback[i].f1) - vec(tree.contact_feedback[i].f1);
  return d.cwiseAbs().maxCoeff();
}

// A chain standing on its four corners, its motors rocking it gently (static friction, the
// corners loaded, unloaded and lifted): the same motion and contact forces as dWorldStep, within
// rounding.
TEST_F(TreeStepperTest, AChainRockingOnTheGroundMovesAsWithDWorldStep) {
  Chain ode(4), tree(4);
  TreeStepper stepper(tree.world, tree.bodies, tree.hinges, {&tree.feedback[0], &tree.feedback[1], &tree.feedback[2]});
  rest_on_ground(ode);
  rest_on_ground(tree);
  double worst = 0.0, worst_force = 0.0, corner_min_n = 1e9, corner_max_n = 0.0;
  for (int k = 0; k < 2000; ++k) {
    ode.set_motors(0.001 * k, 0.3);
    tree.set_motors(0.001 * k, 0.3);
    const double df = step_both(ode, tree, stepper, 0.8);
    worst_force = std::max(worst_force, df);
    worst = std::max(worst, max_state_difference(ode, tree));
    corner_min_n = std::min(corner_min_n, tree.contact_feedback[3].f1[2]);
    corner_max_n = std::max(corner_max_n, tree.contact_feedback[3].f1[2]);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_force, 1e-6);  // N, of about 140 N carried
  EXPECT_EQ(stepper.lcp_fallbacks(), 0u);
  // The motion is not trivial: a corner's load went from over 40 N to nothing.
  EXPECT_GT(corner_max_n, 40.0);
  EXPECT_EQ(corner_min_n, 0.0);
}

// Swung hard, the chain slides and tips on single corners. dWorldStep bounds each friction row
// by mu times its normal's force from the solve without friction, so friction can end up far
// outside mu times the final normal force: the tree stepper does the same by default (the same
// motion as dWorldStep), and keeps it inside with Friction::kFinalNormalForces.
double friction_beyond_pyramid(const Chain& c, double mu) {
  double e = 0.0;
  for (const dJointFeedback& f : c.contact_feedback) {
    e = std::max({e, std::fabs(f.f1[0]) - mu * f.f1[2], std::fabs(f.f1[1]) - mu * f.f1[2]});
  }
  return e;
}

TEST_F(TreeStepperTest, SwungHardItSlidesAsWithDWorldStepOrWithinThePyramid) {
  constexpr double kMu = 0.8;
  for (const TreeStepper::Friction friction :
       {TreeStepper::Friction::kFirstNormalForces, TreeStepper::Friction::kFinalNormalForces}) {
    Chain ode(4), tree(4);
    TreeStepper stepper(tree.world, tree.bodies, tree.hinges, {&tree.feedback[0], &tree.feedback[1], &tree.feedback[2]},
                        friction);
    rest_on_ground(ode);
    rest_on_ground(tree);
    double ode_excess = 0.0, tree_excess = 0.0, worst = 0.0;
    for (int k = 0; k < 1000; ++k) {
      ode.set_motors(0.001 * k, 3.0);
      tree.set_motors(0.001 * k, 3.0);
      step_both(ode, tree, stepper, kMu);
      ode_excess = std::max(ode_excess, friction_beyond_pyramid(ode, kMu));
      tree_excess = std::max(tree_excess, friction_beyond_pyramid(tree, kMu));
      worst = std::max(worst, max_state_difference(ode, tree));
    }
    std::printf("friction beyond mu f_z: dWorldStep %.3g N, tree stepper %.3g N; state difference %.3g\n", ode_excess,
                tree_excess, worst);
    EXPECT_GT(ode_excess, 50.0);
    EXPECT_EQ(stepper.lcp_fallbacks(), 0u);
    EXPECT_EQ(stepper.unsettled_friction_solves(), 0u);
    if (friction == TreeStepper::Friction::kFirstNormalForces) {
      EXPECT_LT(worst, 1e-6);
      EXPECT_NEAR(tree_excess, ode_excess, 1e-3);
    } else {
      EXPECT_LT(tree_excess, 1e-4);
    }
  }
}

// The stepper's accuracy: with no gravity, no motors, no limits and no contacts, a spinning chain
// keeps its joints together and its kinetic energy over 5 s.
TEST_F(TreeStepperTest, AFreeSpinningChainKeepsItsJointsAndItsEnergy) {
  Chain c(5, false);
  for (dJointID h : c.hinges) {
    dJointSetHingeParam(h, dParamFMax, 0.0);
    dJointSetHingeParam(h, dParamLoStop, -dInfinity);
    dJointSetHingeParam(h, dParamHiStop, dInfinity);
  }
  start_moving(c);
  TreeStepper stepper(c.world, c.bodies, c.hinges, {&c.feedback[0], &c.feedback[1], &c.feedback[2], &c.feedback[3]});
  // The first step removes the start velocities' components the hinges do not allow.
  stepper.solve(0.001, {});
  stepper.integrate(0.001);
  const double e0 = c.kinetic_energy();
  double worst_anchor = 0.0, e_min = e0, e_max = e0;
  for (int k = 0; k < 5000; ++k) {
    stepper.solve(0.001, {});
    stepper.integrate(0.001);
    worst_anchor = std::max(worst_anchor, c.max_anchor_error_m());
    e_min = std::min(e_min, c.kinetic_energy());
    e_max = std::max(e_max, c.kinetic_energy());
  }
  EXPECT_LT(worst_anchor, 1e-5);
  EXPECT_GT(e_min, 0.97 * e0);
  EXPECT_LT(e_max, 1.01 * e0);
}

TEST_F(TreeStepperTest, RefusesWhatIsNotATree) {
  Chain c(3);
  EXPECT_THROW(TreeStepper(c.world, c.bodies, {c.hinges[0]}, {&c.feedback[0]}), std::invalid_argument);
  dJointID extra = dJointCreateHinge(c.world, nullptr);
  dJointAttach(extra, c.bodies[2], c.bodies[1]);  // body 1 with two parents, body 2 a second root
  dJointFeedback fb{};
  EXPECT_THROW(TreeStepper(c.world, c.bodies, {c.hinges[0], extra}, {&fb, &fb}), std::invalid_argument);
}

}  // namespace
}  // namespace biped::sim
