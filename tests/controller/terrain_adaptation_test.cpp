// Tests of controller/terrain_adaptation, each of its hooks called as the stabilizer calls it:
// the landing test and the landing phase, the softer gains off the plan (and the tilted gain),
// the settle of an unsupported foot, the edge damping and the turn about the rest point, the
// ground following with its dead band and lead, and phase_gains = false turning it all off.
#include "controller/terrain_adaptation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/controller/component_inputs.h"

namespace biped::controller {
namespace {

using test::hrp2;
using test::hrp2_geometry;
using test::kDt;
using test::kG;
using test::standing_frame;
using test::tilt;

const Kinematics& kin() {
  static const Kinematics k(hrp2());
  return k;
}

double weight_n() { return hrp2_geometry().total_mass_kg * kG; }

// A state estimator that has seen the robot standing with its waist (and so its soles, in
// half-sitting) rolled by `roll`: what check_tilt() and follow_ground() read as the sole's
// orientation.
class TiltedSoles {
 public:
  explicit TiltedSoles(double roll) : estimator_(params(), kin(), hrp2_geometry()) {
    estimator_.initialise(standing_frame());
    set(roll, 1);
  }
  void set(double roll, std::uint64_t tick) {
    estimator_.update(standing_frame(tilt(roll, 0.0), tilt(roll_, 0.0)), tick, SupportInput{});
    roll_ = roll;
  }
  StateEstimator& estimator() { return estimator_; }

 private:
  // The attitude filter without its accelerometer correction: it follows the gyro exactly.
  static StateEstimatorParams params() {
    StateEstimatorParams p;
    p.gravity_m_s2 = kG;
    p.attitude.accel_correction_gain_1_s = 0.0;
    return p;
  }
  StateEstimator estimator_;
  double roll_ = 0.0;  // of the last frame
};

TerrainAdaptation make(const ControllerParams& c = ControllerParams{}) {
  return TerrainAdaptation(c.reactive, c.landing, c.off_plan, c.ground_follow, c.stabilizer, hrp2_geometry());
}

TEST(TerrainAdaptation, TheLandingTestUsesTheHeightAndTimeTolerances) {
  const TerrainAdaptation t = make();
  EXPECT_FALSE(t.unexpected(0.004, 0.0));
  EXPECT_TRUE(t.unexpected(0.006, 0.0));
  EXPECT_TRUE(t.unexpected(-0.006, 0.0));
  EXPECT_FALSE(t.unexpected(0.0, -0.029));
  EXPECT_TRUE(t.unexpected(0.0, 0.031));
  EXPECT_TRUE(t.unexpected(0.0, -0.031));
}

TEST(TerrainAdaptation, AnOffPlanLandingStartsALandingPhaseThatEndsHoldingItsAngle) {
  TerrainAdaptation t = make();
  EXPECT_TRUE(t.on_landing(kRight, true, 2.0));
  EXPECT_TRUE(t.landed_off_plan(kRight));
  EXPECT_FALSE(t.in_landing_phase(kLeft));
  // landing_compliance_s = 0.25 s: 50 ticks.
  RollPitch hold{0.0, 0.0};
  for (int k = 0; k < 49; ++k) {
    ASSERT_TRUE(t.in_landing_phase(kRight)) << k;
    t.count_landing_tick(kRight, RollPitch{0.001 * k, -0.002 * k}, hold);
  }
  EXPECT_TRUE(t.in_landing_phase(kRight));
  EXPECT_EQ(hold[0], 0.0);
  t.count_landing_tick(kRight, RollPitch{0.03, -0.02}, hold);
  EXPECT_FALSE(t.in_landing_phase(kRight));
  // landing_hold_angle: the angle reached is the one held for the rest of the support.
  EXPECT_EQ(hold[0], 0.03);
  EXPECT_EQ(hold[1], -0.02);
}

TEST(TerrainAdaptation, AnOnPlanLandingHasNoLandingPhase) {
  TerrainAdaptation t = make();
  EXPECT_FALSE(t.on_landing(kRight, false, 2.0));
  EXPECT_FALSE(t.in_landing_phase(kRight));
  EXPECT_FALSE(t.landed_off_plan(kRight));
}

TEST(TerrainAdaptation, GainsAreSofterOffThePlanAndTheStabilizersOnIt) {
  const ControllerParams rp;
  const StabilizerParams& sp = rp.stabilizer;
  TerrainAdaptation t = make(rp);
  EXPECT_EQ(t.damping_gain_nms_rad(kRight), sp.damping_nms_rad);
  EXPECT_EQ(t.force_difference_damping_ns_m(), sp.force_difference_damping_ns_m);
  t.on_landing(kRight, true, 2.0);
  EXPECT_EQ(t.damping_gain_nms_rad(kRight), rp.off_plan.damping_nms_rad);
  EXPECT_EQ(t.damping_gain_nms_rad(kLeft), sp.damping_nms_rad);
  EXPECT_EQ(t.force_difference_damping_ns_m(), rp.off_plan.force_difference_damping_ns_m);
  EXPECT_LT(rp.off_plan.damping_nms_rad, sp.damping_nms_rad);
  // Its next landing on the plan makes it stiff again.
  t.on_landing(kRight, false, 3.0);
  EXPECT_EQ(t.damping_gain_nms_rad(kRight), sp.damping_nms_rad);
  EXPECT_EQ(t.force_difference_damping_ns_m(), sp.force_difference_damping_ns_m);
}

TEST(TerrainAdaptation, AnInheritedOffPlanGainIsTheStabilizers) {
  ControllerParams rp;
  rp.off_plan.damping_nms_rad = std::nullopt;  // `inherit`
  rp.off_plan.force_difference_damping_ns_m = std::nullopt;
  TerrainAdaptation t = make(rp);
  t.on_landing(kLeft, true, 2.0);
  EXPECT_EQ(t.damping_gain_nms_rad(kLeft), StabilizerParams{}.damping_nms_rad);
  EXPECT_EQ(t.force_difference_damping_ns_m(), StabilizerParams{}.force_difference_damping_ns_m);
}

TEST(TerrainAdaptation, ALoadedSoleThatTiltsAfterAnOnPlanLandingGetsTheTiltedGain) {
  const ControllerParams rp;
  TiltedSoles soles(0.02);                 // beyond off_plan_tilt_rad = 0.015
  const double loaded = 0.5 * weight_n();  // beyond ground_follow_min_load (0.3) of the weight
  {
    TerrainAdaptation t = make(rp);
    t.on_landing(kRight, false, 2.0);
    t.check_tilt(kRight, 2.1, loaded, weight_n(), false, soles.estimator());
    EXPECT_TRUE(t.landed_off_plan(kRight));
    EXPECT_FALSE(t.in_landing_phase(kRight));  // it carries the body already
    EXPECT_EQ(t.damping_gain_nms_rad(kRight), rp.off_plan.tilted_damping_nms_rad);
  }
  {
    // After the window (0.3 s from the touch-down), unloaded, swinging: nothing.
    TerrainAdaptation t = make(rp);
    t.on_landing(kRight, false, 2.0);
    t.check_tilt(kRight, 2.31, loaded, weight_n(), false, soles.estimator());
    t.check_tilt(kRight, 2.1, 0.2 * weight_n(), weight_n(), false, soles.estimator());
    t.check_tilt(kRight, 2.1, loaded, weight_n(), true, soles.estimator());
    EXPECT_FALSE(t.landed_off_plan(kRight));
    EXPECT_EQ(t.damping_gain_nms_rad(kRight), StabilizerParams{}.damping_nms_rad);
  }
  {
    // A sole within the tilt limit.
    TiltedSoles flat_enough(0.01);
    TerrainAdaptation t = make(rp);
    t.on_landing(kRight, false, 2.0);
    t.check_tilt(kRight, 2.1, loaded, weight_n(), false, flat_enough.estimator());
    EXPECT_FALSE(t.landed_off_plan(kRight));
  }
}

TEST(TerrainAdaptation, TheLastLandedFootIsLoweredWhenItShouldCarryWeightAndDoesNotTouch) {
  TerrainAdaptation t = make();
  double z = 0.02;
  // 300 N expected (> landing_settle_force_n), 10 N felt (< vertical_release_n): after
  // landing_settle_delay_s (6 ticks) it goes down at landing_settle_speed_m_s.
  for (int k = 0; k < 6; ++k) {
    t.settle(kRight, 300.0, false, 10.0, kRight, z);
    EXPECT_EQ(z, 0.02) << k;
  }
  t.settle(kRight, 300.0, false, 10.0, kRight, z);
  EXPECT_NEAR(z, 0.02 - kDt * 0.03, 1e-15);
  t.settle(kRight, 300.0, false, 10.0, kRight, z);
  EXPECT_NEAR(z, 0.02 - 2.0 * kDt * 0.03, 1e-15);
  // It touches: the count starts again.
  const double touched = z;
  t.settle(kRight, 300.0, false, 30.0, kRight, z);
  for (int k = 0; k < 6; ++k) t.settle(kRight, 300.0, false, 10.0, kRight, z);
  EXPECT_EQ(z, touched);
}

TEST(TerrainAdaptation, OnlyTheLastLandedSupportingFootThatShouldCarryWeightIsLowered) {
  TerrainAdaptation t = make();
  double other = 0.0, swinging = 0.0, light = 0.0;
  for (int k = 0; k < 20; ++k) {
    t.settle(kRight, 300.0, false, 10.0, kLeft, other);   // the left foot landed last
    t.settle(kLeft, 300.0, true, 10.0, kLeft, swinging);  // in the air
    t.settle(kLeft, 50.0, false, 10.0, kLeft, light);     // not expected to carry anything
  }
  EXPECT_EQ(other, 0.0);
  EXPECT_EQ(swinging, 0.0);
  EXPECT_EQ(light, 0.0);
  // ... unless it is in its landing phase (landing_settle_in_landing_phase).
  t.on_landing(kLeft, true, 2.0);
  for (int k = 0; k < 7; ++k) t.settle(kLeft, 50.0, false, 10.0, kLeft, light);
  EXPECT_NEAR(light, -kDt * 0.03, 1e-15);
}

TEST(TerrainAdaptation, EdgeDampingTurnsASoleRestingOnItsRimFlat) {
  const TerrainAdaptation t = make();
  const Eigen::Vector3d sole(0.3, -0.1, 0.0);
  const Eigen::Vector2d far_zmp(0.3, 0.1);           // the desired ZMP over the other foot
  const double hl = 0.7 * 0.1086, hw = 0.7 * 0.069;  // landing_flat_fraction of the sole
  {
    // On the heel: the toe goes down (positive pitch) at (excess x F_z) / landing_edge_damping.
    RollPitch d{0.0, 0.0};
    t.edge_damping(kRight, 300.0, Eigen::Vector2d(-0.09, 0.0), far_zmp, far_zmp, sole, d);
    EXPECT_NEAR(d[1], kDt * (0.09 - hl) * 300.0 / 10.0, 1e-15);
    EXPECT_EQ(d[0], 0.0);
  }
  {
    // On the toe: the other way.
    RollPitch d{0.0, 0.0};
    t.edge_damping(kRight, 300.0, Eigen::Vector2d(0.09, 0.0), far_zmp, far_zmp, sole, d);
    EXPECT_NEAR(d[1], -kDt * (0.09 - hl) * 300.0 / 10.0, 1e-15);
  }
  {
    // On the left rim: the right edge goes down (positive roll).
    RollPitch d{0.0, 0.0};
    t.edge_damping(kRight, 300.0, Eigen::Vector2d(0.0, 0.06), far_zmp, far_zmp, sole, d);
    EXPECT_NEAR(d[0], kDt * (0.06 - hw) * 300.0 / 10.0, 1e-15);
    EXPECT_EQ(d[1], 0.0);
  }
  {
    // Flat (centre of pressure within the fraction): no turn; a heavy load: the rate limit.
    RollPitch d{0.0, 0.0};
    t.edge_damping(kRight, 300.0, Eigen::Vector2d(0.07, -0.04), far_zmp, far_zmp, sole, d);
    EXPECT_EQ(d[0], 0.0);
    EXPECT_EQ(d[1], 0.0);
    t.edge_damping(kRight, 5000.0, Eigen::Vector2d(-0.1, 0.0), far_zmp, far_zmp, sole, d);
    EXPECT_NEAR(d[1], kDt * 1.5, 1e-15);
  }
  {
    // On the heel where the stabilizer wants the centre of pressure (the desired ZMP on this
    // sole, saturated at its heel): no sign of a tilted sole.
    RollPitch d{0.0, 0.0};
    const Eigen::Vector2d heel = sole.head<2>() + Eigen::Vector2d(-0.09, 0.0);
    t.edge_damping(kRight, 300.0, Eigen::Vector2d(-0.09, 0.0), heel, heel, sole, d);
    EXPECT_EQ(d[1], 0.0);
  }
}

Eigen::Matrix3d roll_pitch(const RollPitch& d) {
  return (Eigen::AngleAxisd(d[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(d[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(TerrainAdaptation, TheEdgeDampingsTurnKeepsThePointTheSoleRestsOnWhereItIs) {
  TerrainAdaptation t = make();
  t.on_landing(kRight, true, 2.0);
  const Eigen::Vector3d sole0(0.3, -0.1, 0.0);
  Eigen::Vector3d sole = sole0;
  const Eigen::Vector2d rest(-0.1, 0.02);  // the centre of pressure at the first loaded tick
  const Eigen::Vector3d rest_world = sole0 + Eigen::Vector3d(rest.x(), rest.y(), 0.0);
  RollPitch before{0.0, 0.0};
  const RollPitch turns[3] = {{0.0, 0.05}, {0.01, 0.08}, {-0.02, 0.03}};
  for (int k = 0; k < 3; ++k) {
    const RollPitch& d = turns[k];
    // Later ticks' centres of pressure (the sole rocks) do not move the rest point.
    const Eigen::Vector2d cop = k == 0 ? rest : Eigen::Vector2d(0.05, 0.0);
    t.turn_about_rest_point(kRight, cop, before, d, sole);
    EXPECT_NEAR((sole + roll_pitch(d) * Eigen::Vector3d(rest.x(), rest.y(), 0.0) - rest_world).norm(), 0.0,
                1e-15)
        << k;
    before = d;
  }
  // Turning toe down about the heel lowers the sole centre.
  EXPECT_LT(sole.z(), 0.0);

  ControllerParams about_centre;
  about_centre.landing.edge_pivot = false;
  TerrainAdaptation c = make(about_centre);
  c.on_landing(kRight, true, 2.0);
  Eigen::Vector3d s = sole0;
  c.turn_about_rest_point(kRight, rest, RollPitch{0.0, 0.0}, RollPitch{0.0, 0.05}, s);
  EXPECT_EQ(s, sole0);
}

TEST(TerrainAdaptation, GroundFollowingTurnsTowardTheSolesOrientationBeyondTheDeadBand) {
  TiltedSoles soles(0.02);
  const double loaded = 0.5 * weight_n();
  {
    TerrainAdaptation t = make();
    RollPitch d{0.0, 0.0}, hold{0.0, 0.0};
    t.follow_ground(kRight, 1, loaded, weight_n(), Eigen::Vector2d::Zero(), soles.estimator(), d, hold);
    // gain 40 1/s on the part beyond 3 mrad; the pitch (0) is within the band.
    const double step = kDt * 40.0 * (0.02 - 0.003);
    EXPECT_NEAR(d[0], step, 1e-12);
    EXPECT_NEAR(hold[0], step, 1e-12);
    EXPECT_EQ(d[1], 0.0);
    // The next tick the sole has turned 5 mrad further away from the held angle (it tips): the
    // lead turns the ankle with it (ground_follow_lead = 1), then the gain acts on the rest.
    soles.set(0.025, 2);
    t.follow_ground(kRight, 2, loaded, weight_n(), Eigen::Vector2d::Zero(), soles.estimator(), d, hold);
    const double lead = 0.005;
    const double step2 = kDt * 40.0 * (0.025 - (step + lead) - 0.003);
    EXPECT_NEAR(d[0], step + lead + step2, 1e-9);
    EXPECT_NEAR(hold[0], step + lead + step2, 1e-9);
    soles.set(0.02, 3);  // for the next case
  }
  {
    // No lead across a gap in the ticks (the turn is per tick).
    TerrainAdaptation t = make();
    RollPitch d{0.0, 0.0}, hold{0.0, 0.0};
    t.follow_ground(kRight, 1, loaded, weight_n(), Eigen::Vector2d::Zero(), soles.estimator(), d, hold);
    soles.set(0.025, 5);
    t.follow_ground(kRight, 5, loaded, weight_n(), Eigen::Vector2d::Zero(), soles.estimator(), d, hold);
    const double step = kDt * 40.0 * (0.02 - 0.003);
    EXPECT_NEAR(d[0], step + kDt * 40.0 * (0.025 - step - 0.003), 1e-9);
  }
}

TEST(TerrainAdaptation, GroundFollowingNeedsALoadedSoleCentredEnoughAndAGain) {
  TiltedSoles soles(0.02);
  const double loaded = 0.5 * weight_n();
  const Eigen::Vector2d near_rim(0.65 * 0.1086, 0.0);  // beyond ground_follow_cop_fraction (0.6)
  auto turned = [&](TerrainAdaptation& t, double fz, const Eigen::Vector2d& cop) {
    RollPitch d{0.0, 0.0}, hold{0.0, 0.0};
    t.follow_ground(kRight, 1, fz, weight_n(), cop, soles.estimator(), d, hold);
    return d[0] != 0.0 || d[1] != 0.0 || hold[0] != 0.0 || hold[1] != 0.0;
  };
  TerrainAdaptation on_plan = make();
  EXPECT_TRUE(turned(on_plan, loaded, Eigen::Vector2d::Zero()));
  EXPECT_FALSE(turned(on_plan, 0.25 * weight_n(), Eigen::Vector2d::Zero()));
  EXPECT_FALSE(turned(on_plan, loaded, near_rim));
  // Off the plan the sole counts as resting on the ground out to 0.7 of its half length.
  TerrainAdaptation off_plan = make();
  off_plan.on_landing(kRight, true, 0.0);
  EXPECT_TRUE(turned(off_plan, loaded, near_rim));
  ControllerParams no_gain;
  no_gain.ground_follow.gain_1_s = 0.0;
  TerrainAdaptation off = make(no_gain);
  EXPECT_FALSE(turned(off, loaded, Eigen::Vector2d::Zero()));
}

TEST(TerrainAdaptation, WithoutPhaseGainsNothingChanges) {
  ControllerParams rp;
  rp.reactive.phase_gains = false;
  TerrainAdaptation t = make(rp);
  EXPECT_FALSE(t.on_landing(kRight, true, 2.0));
  EXPECT_FALSE(t.in_landing_phase(kRight));
  EXPECT_FALSE(t.landed_off_plan(kRight));
  EXPECT_EQ(t.damping_gain_nms_rad(kRight), StabilizerParams{}.damping_nms_rad);
  EXPECT_EQ(t.force_difference_damping_ns_m(), StabilizerParams{}.force_difference_damping_ns_m);
  TiltedSoles soles(0.05);
  t.check_tilt(kRight, 2.1, 0.5 * weight_n(), weight_n(), false, soles.estimator());
  EXPECT_FALSE(t.landed_off_plan(kRight));
  double z = 0.0;
  for (int k = 0; k < 20; ++k) t.settle(kRight, 300.0, false, 0.0, kRight, z);
  EXPECT_EQ(z, 0.0);
}

}  // namespace
}  // namespace biped::controller

namespace biped::controller {
namespace {

// Each group beyond the paper has its switch: with it off an off-plan landing starts no landing
// phase (landing), keeps the stabilizer's gains (off_plan) and no tilt makes it off the plan.
TEST(TerrainAdaptation, EachGroupsSwitchTurnsItOff) {
  ControllerParams no_landing;
  no_landing.landing.enabled = false;
  TerrainAdaptation a = make(no_landing);
  EXPECT_TRUE(a.on_landing(kRight, true, 2.0));  // still off the plan ...
  EXPECT_FALSE(a.in_landing_phase(kRight));      // ... without a landing phase
  EXPECT_EQ(a.damping_gain_nms_rad(kRight), *OffPlanParams{}.damping_nms_rad);  // the off-plan gains stay

  ControllerParams no_gains;
  no_gains.off_plan.enabled = false;
  TerrainAdaptation b = make(no_gains);
  EXPECT_TRUE(b.on_landing(kRight, true, 2.0));
  EXPECT_TRUE(b.in_landing_phase(kRight));
  EXPECT_EQ(b.damping_gain_nms_rad(kRight), StabilizerParams{}.damping_nms_rad);
  EXPECT_EQ(b.force_difference_damping_ns_m(), StabilizerParams{}.force_difference_damping_ns_m);
  TerrainAdaptation c = make(no_gains);
  c.on_landing(kRight, false, 2.0);
  TiltedSoles soles(0.05);
  c.check_tilt(kRight, 2.1, 0.5 * weight_n(), weight_n(), false, soles.estimator());
  EXPECT_FALSE(c.landed_off_plan(kRight));
}

}  // namespace
}  // namespace biped::controller
