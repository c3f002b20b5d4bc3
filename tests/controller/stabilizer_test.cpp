// Tests of controller/stabilizer with a real state estimator fed hand-made sensor frames (the
// robot standing in half-sitting, chosen loads and centres of pressure, chosen waist tilts) and
// a hand-made pattern output: the ZMP feedback and its limits, the distribution of the desired
// ZMP and the weight, the sign and size of eq. (18)'s foot damping, the force difference
// control, the posture control, the disabled stabilizer, and the terrain adaptation's softer
// gain reaching eq. (18).
#include "controller/stabilizer.h"

#include <gtest/gtest.h>

#include "tests/controller/component_inputs.h"

namespace biped::controller {
namespace {

using test::hrp2;
using test::hrp2_geometry;
using test::kDt;
using test::kG;
using test::load_at;
using test::standing_frame;
using test::tilt;

const Kinematics& kin() {
  static const Kinematics k(hrp2());
  return k;
}

// The attitude filter without its accelerometer correction: it follows the rig's gyro exactly.
StateEstimatorParams estimator_params() {
  StateEstimatorParams p;
  p.gravity_m_s2 = kG;
  p.attitude.accel_correction_gain_1_s = 0.0;
  return p;
}

struct Loads {
  std::array<double, 2> fz_n{0.0, 0.0};
  std::array<Eigen::Vector2d, 2> cop_sole_m{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

// The robot standing; each tick() gives the estimator a sensor frame with `loads` and the
// stabilizer a pattern whose reference ZMP is `ref_zmp` and whose reference COG is the
// measured one minus `cog_error` (and likewise for the velocity).
class StabilizerRig {
 public:
  explicit StabilizerRig(const StabilizerParams& sp = StabilizerParams{},
                         const ControllerParams& c = ControllerParams{})
      : estimator(estimator_params(), kin(), hrp2_geometry()),
        terrain(c.reactive, c.landing, c.off_plan, c.ground_follow, sp, hrp2_geometry()),
        stabilizer(sp, hrp2_geometry(), kG) {
    soles = estimator.initialise(standing_frame()).soles_m;
  }

  const StabilizerOutput& tick(int swing_foot, const Loads& loads, const Eigen::Vector2d& ref_zmp,
                               const Eigen::Vector2d& cog_error = Eigen::Vector2d::Zero(),
                               const Eigen::Vector2d& cog_vel_error = Eigen::Vector2d::Zero()) {
    SensorFrame s = standing_frame(attitude, fed_attitude_);
    fed_attitude_ = attitude;
    for (int f = 0; f < 2; ++f) {
      const std::size_t fi = static_cast<std::size_t>(f);
      s.ankle_ft[fi] = load_at(hrp2_geometry(), f, loads.cop_sole_m[fi], loads.fz_n[fi]);
    }
    SupportInput in;
    in.swing_foot = swing_foot;
    in.planned_soles_m = soles;
    const Estimate& est = estimator.update(s, tick_, in);
    pattern.ref_zmp_m = ref_zmp;
    pattern.ref_cog_m = est.cog_m.head<2>() - cog_error;
    pattern.ref_cog_vel_m_s = est.cog_vel_m_s - cog_vel_error;
    support = swing_foot >= 0
                  ? hrp2_geometry().sole_polygon(soles[static_cast<std::size_t>(1 - swing_foot)], 0.01)
                  : ConvexPolygon::hull_of(hrp2_geometry().sole_polygon(soles[kRight], 0.01),
                                           hrp2_geometry().sole_polygon(soles[kLeft], 0.01));
    const StabilizerOutput& out =
        stabilizer.update({tick_, &pattern, &support, swing_foot, -1}, estimator, terrain, soles);
    ++tick_;
    return out;
  }

  Eigen::Vector2d sole(int f) const { return soles[static_cast<std::size_t>(f)].head<2>(); }
  Eigen::Vector2d midpoint() const { return 0.5 * (sole(kRight) + sole(kLeft)); }
  double t() const { return static_cast<double>(tick_) * kDt; }
  double weight_n() const { return hrp2_geometry().total_mass_kg * kG; }

  StateEstimator estimator;
  TerrainAdaptation terrain;
  Stabilizer stabilizer;
  std::array<Eigen::Vector3d, 2> soles;
  PatternGeneratorOutput pattern;
  ConvexPolygon support;
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();

 private:
  Eigen::Quaterniond fed_attitude_ = Eigen::Quaterniond::Identity();  // the attitude of the last frame
  std::uint64_t tick_ = 1000;  // 5 s: long after the initial touch-down (no tilt window)
};

Loads both(double right_n, double left_n) {
  Loads l;
  l.fz_n = {right_n, left_n};
  return l;
}

Loads on_right(double fz_n, const Eigen::Vector2d& cop = Eigen::Vector2d::Zero()) {
  Loads l;
  l.fz_n = {fz_n, 0.0};
  l.cop_sole_m[kRight] = cop;
  return l;
}

TEST(Stabilizer, ZmpFeedbackAddsTheGainsTimesTheCogError) {
  StabilizerRig rig;
  const Eigen::Vector2d ref = rig.midpoint();
  // COG 10 mm ahead of and 5 mm right of the reference, 0.02 m/s faster forward.
  const StabilizerOutput& out =
      rig.tick(-1, both(280.0, 280.0), ref, Eigen::Vector2d(0.01, -0.005), Eigen::Vector2d(0.02, 0.0));
  EXPECT_NEAR(out.desired_zmp_m.x(), ref.x() + 1.41 * 0.01 + 0.40 * 0.02, 1e-12);
  EXPECT_NEAR(out.desired_zmp_m.y(), ref.y() - 1.41 * 0.005, 1e-12);
}

TEST(Stabilizer, ZmpFeedbackIsLimitedPerAxisAndKeptInTheSupport) {
  {
    StabilizerRig rig;
    const Eigen::Vector2d ref = rig.midpoint();
    const StabilizerOutput& out = rig.tick(-1, both(280.0, 280.0), ref, Eigen::Vector2d(0.1, 0.002));
    EXPECT_NEAR(out.desired_zmp_m.x(), ref.x() + 0.05, 1e-12);  // max_zmp_correction_m
    EXPECT_NEAR(out.desired_zmp_m.y(), ref.y() + 1.41 * 0.002, 1e-12);
  }
  {
    // Near the toes the same correction would leave the support polygon: it stops on its edge.
    StabilizerRig rig;
    const Eigen::Vector2d ref = rig.midpoint() + Eigen::Vector2d(0.09, 0.0);
    const StabilizerOutput& out = rig.tick(-1, both(280.0, 280.0), ref, Eigen::Vector2d(0.1, 0.0));
    EXPECT_NEAR(out.desired_zmp_m.x(), rig.sole(kRight).x() + 0.1086 - 0.01, 1e-12);
    EXPECT_NEAR(out.desired_zmp_m.y(), ref.y(), 1e-12);
  }
}

TEST(Stabilizer, NoZmpFeedbackWithoutAValidMeasuredZmp) {
  StabilizerRig rig;
  const Eigen::Vector2d ref = rig.midpoint();
  const StabilizerOutput& out = rig.tick(-1, both(20.0, 20.0), ref, Eigen::Vector2d(0.01, 0.01));
  EXPECT_EQ(out.desired_zmp_m, ref);
}

TEST(Stabilizer, DoubleSupportSharesTheWeightByWhereTheDesiredZmpLiesBetweenTheFeet) {
  StabilizerRig rig;
  const Eigen::Vector2d cr = rig.sole(kRight), cl = rig.sole(kLeft);
  const double w = rig.weight_n();
  const StabilizerOutput& out = rig.tick(-1, both(280.0, 280.0), rig.midpoint());
  EXPECT_NEAR(out.force_ref_n[kRight], 0.5 * w, 1e-9);
  EXPECT_NEAR(out.force_ref_n[kLeft], 0.5 * w, 1e-9);
  // A quarter of the way from the left foot to the right one: a quarter of the weight on the right.
  const Eigen::Vector2d quarter = cl + 0.25 * (cr - cl);
  rig.tick(-1, both(280.0, 280.0), quarter);
  EXPECT_NEAR(out.force_ref_n[kRight], 0.25 * w, 1e-9);
  EXPECT_NEAR(out.force_ref_n[kLeft], 0.75 * w, 1e-9);
  // Each foot's reference centre of pressure is the desired ZMP brought onto its sole: inside
  // the left sole (5 cm from its centre), on the inner edge of the right one.
  ASSERT_LT(0.25 * (cr - cl).norm(), 0.069);
  ASSERT_GT(0.75 * (cr - cl).norm(), 0.069);
  EXPECT_NEAR((out.cop_ref_m[kLeft] - quarter).norm(), 0.0, 1e-12);
  EXPECT_NEAR(out.cop_ref_m[kRight].x(), quarter.x(), 1e-12);
  EXPECT_NEAR(out.cop_ref_m[kRight].y(), cr.y() + 0.069, 1e-12);
  // All on the right foot when the desired ZMP is under it.
  rig.tick(-1, both(280.0, 280.0), cr);
  EXPECT_NEAR(out.force_ref_n[kRight], w, 1e-9);
  EXPECT_NEAR(out.force_ref_n[kLeft], 0.0, 1e-9);
}

TEST(Stabilizer, SingleSupportPutsTheWeightOnTheStanceFoot) {
  StabilizerRig rig;
  const StabilizerOutput& out = rig.tick(kLeft, on_right(500.0), rig.sole(kRight));
  EXPECT_EQ(out.force_ref_n[kRight], rig.weight_n());
  EXPECT_EQ(out.force_ref_n[kLeft], 0.0);
}

TEST(Stabilizer, FootDampingTurnsTheSoleTowardTheReferenceCentreOfPressure) {
  // Eq. (18): the reference 20 mm ahead of and 10 mm right of the measured centre of pressure
  // (the sole centre) under 500 N. A positive pitch puts the toe down, which moves the centre
  // of pressure forward; a positive roll lowers the sole's right edge.
  {
    StabilizerRig rig;
    rig.tick(kLeft, on_right(500.0), rig.sole(kRight) + Eigen::Vector2d(0.02, -0.01));
    EXPECT_NEAR(rig.stabilizer.damping_rad(kRight)[1], kDt * 0.02 * 500.0 / 1000.0, 1e-15);
    EXPECT_NEAR(rig.stabilizer.damping_rad(kRight)[0], kDt * 0.01 * 500.0 / 1000.0, 1e-15);
    EXPECT_EQ(rig.stabilizer.damping_rad(kLeft)[0], 0.0);  // the swing foot
    EXPECT_EQ(rig.stabilizer.damping_rad(kLeft)[1], 0.0);
  }
  {
    // The same error seen from the other side: the reference at the sole centre, the measured
    // centre of pressure 20 mm ahead and 10 mm right: the other way.
    StabilizerRig rig;
    rig.tick(kLeft, on_right(500.0, Eigen::Vector2d(0.02, -0.01)), rig.sole(kRight));
    EXPECT_NEAR(rig.stabilizer.damping_rad(kRight)[1], -kDt * 0.02 * 500.0 / 1000.0, 1e-15);
    EXPECT_NEAR(rig.stabilizer.damping_rad(kRight)[0], -kDt * 0.01 * 500.0 / 1000.0, 1e-15);
  }
}

TEST(Stabilizer, AFootBelowTheMinimumForceIsNotDamped) {
  StabilizerRig rig;
  rig.tick(kLeft, on_right(35.0), rig.sole(kRight) + Eigen::Vector2d(0.02, -0.01));  // < damping_min_force_n
  EXPECT_EQ(rig.stabilizer.damping_rad(kRight)[0], 0.0);
  EXPECT_EQ(rig.stabilizer.damping_rad(kRight)[1], 0.0);
}

TEST(Stabilizer, FootDampingIsLimited) {
  StabilizerParams sp;
  sp.damping_nms_rad = 10.0;  // 1 rad/s for this error: beyond the limit within a second
  StabilizerRig rig(sp);
  for (int k = 0; k < 300; ++k)
    rig.tick(kLeft, on_right(500.0), rig.sole(kRight) + Eigen::Vector2d(0.02, 0.0));
  EXPECT_EQ(rig.stabilizer.damping_rad(kRight)[1], 0.17);
}

TEST(Stabilizer, ForceDifferenceLowersTheFootThatCarriesTooLittle) {
  // Equal references (the desired ZMP midway), the right foot carrying 400 N and the left 150 N:
  // dz' = (df_ref - df) / D_z = (0 - (150 - 400)) / 200000. The controller raises the right sole
  // by dz / 2 and lowers the left one by dz / 2 (WalkingController::sole_targets), so a positive
  // dz pushes the under-loaded left foot down.
  {
    StabilizerRig rig;
    rig.tick(-1, both(400.0, 150.0), rig.midpoint());
    EXPECT_NEAR(rig.stabilizer.force_difference_m(), kDt * 250.0 / 200000.0, 1e-18);
    // In single support it relaxes with its time constant (1 s).
    const double dz = rig.stabilizer.force_difference_m();
    rig.tick(kLeft, on_right(550.0), rig.sole(kRight));
    EXPECT_NEAR(rig.stabilizer.force_difference_m(), dz * (1.0 - kDt / 1.0), 1e-18);
  }
  {
    StabilizerRig rig;
    rig.tick(-1, both(150.0, 400.0), rig.midpoint());
    EXPECT_NEAR(rig.stabilizer.force_difference_m(), -kDt * 250.0 / 200000.0, 1e-18);
  }
}

TEST(Stabilizer, PostureCorrectionOpposesTheWaistTilt) {
  StabilizerRig rig;
  rig.attitude = tilt(0.04, -0.03);
  rig.tick(-1, both(280.0, 280.0), rig.midpoint());
  EXPECT_NEAR(rig.stabilizer.posture_rad()[0], -kDt * 0.5 * 0.04, 1e-12);
  EXPECT_NEAR(rig.stabilizer.posture_rad()[1], kDt * 0.5 * 0.03, 1e-12);
}

TEST(Stabilizer, ADisabledStabilizerCorrectsNothing) {
  StabilizerParams sp;
  sp.enabled = false;
  StabilizerRig rig(sp);
  rig.attitude = tilt(0.04, -0.03);
  Loads l = both(400.0, 150.0);
  l.cop_sole_m[kRight] = Eigen::Vector2d(0.03, 0.02);
  const Eigen::Vector2d ref = rig.midpoint();
  for (int k = 0; k < 10; ++k) {
    const StabilizerOutput& out =
        rig.tick(-1, l, ref, Eigen::Vector2d(0.01, 0.01), Eigen::Vector2d(0.05, 0.0));
    EXPECT_EQ(out.desired_zmp_m, ref);
  }
  for (int f = 0; f < 2; ++f) {
    EXPECT_EQ(rig.stabilizer.damping_rad(f)[0], 0.0);
    EXPECT_EQ(rig.stabilizer.damping_rad(f)[1], 0.0);
  }
  EXPECT_EQ(rig.stabilizer.force_difference_m(), 0.0);
  EXPECT_EQ(rig.stabilizer.posture_rad()[0], 0.0);
  EXPECT_EQ(rig.stabilizer.posture_rad()[1], 0.0);
}

TEST(Stabilizer, AFootThatLandedOffThePlanIsDampedWithTheSofterGainAfterItsLandingPhase) {
  StabilizerRig rig;
  const Eigen::Vector2d ref = rig.sole(kRight) + Eigen::Vector2d(0.02, -0.01);
  ASSERT_TRUE(rig.terrain.on_landing(kRight, true, rig.t()));
  // Landing phase (controller.landing.compliance_s = 50 ticks): the edge damping replaces eq. (18), and a
  // sole whose centre of pressure is in its middle is flat: it does not turn.
  for (int k = 0; k < 50; ++k) {
    ASSERT_TRUE(rig.terrain.in_landing_phase(kRight)) << k;
    rig.tick(kLeft, on_right(500.0), ref);
    EXPECT_EQ(rig.stabilizer.damping_rad(kRight)[1], 0.0) << k;
  }
  EXPECT_FALSE(rig.terrain.in_landing_phase(kRight));
  // Then eq. (18) with off_plan_damping_nms_rad (400 instead of 1000).
  rig.tick(kLeft, on_right(500.0), ref);
  EXPECT_NEAR(rig.stabilizer.damping_rad(kRight)[1], kDt * 0.02 * 500.0 / 400.0, 1e-15);
  EXPECT_NEAR(rig.stabilizer.damping_rad(kRight)[0], kDt * 0.01 * 500.0 / 400.0, 1e-15);
}

}  // namespace
}  // namespace biped::controller
