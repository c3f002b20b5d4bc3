// Tests of controller/reactive_swing, fed tick by tick as the controller feeds it (react, then
// advance) with hand-made ankle readings: the swing foot's mode (stiff while it unloads, then
// compliant), a horizontal collision (eq. (22)) that holds the foot and moves the landing to
// where it stopped, the release far from the landing (eq. (14) and the landing's delay), the
// vertical contact (eq. (23)) that lands the foot and ends the single support (eqs. (15)-(16)),
// and the switches that turn these off.
#include "controller/reactive_swing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/controller/component_inputs.h"

namespace biped::controller {
namespace {

using test::EventLog;
using test::hrp2_geometry;
using test::kDt;
using test::kG;

constexpr double kComHeight_m = 0.79;  // ControllerParams::com_height_m

// The first single support of a two-step walk, right foot swinging from `right_start` to its
// footprint 0.25 m ahead, the left foot standing at (0, 0.105): entered at tick 320 (t = 1.6 s),
// planned landing at tick 460 (2.3 s). The tick loop is the controller's: the estimate of the
// tick (the last command executed: the encoders see the sole where it was commanded), react(),
// then advance().
class SwingRig {
 public:
  explicit SwingRig(const ReactiveParams& rp = ReactiveParams{},
                    const Eigen::Vector3d& right_start = Eigen::Vector3d(0.0, -0.105, 0.0),
                    double stance_z_m = 0.0, const ClearanceParams& clearance = ClearanceParams{},
                    const ReleaseParams& release = ReleaseParams{})
      : reactive(rp, release, clearance, SwingParams{}, hrp2_geometry(), kG, kComHeight_m) {
    WalkPlanParams w;
    w.enabled = true;
    w.steps = 2;
    w.step_lengths_m = {0.25};
    planned = {right_start, Eigen::Vector3d(0.0, 0.105, stance_z_m)};
    schedule.build(w, 0.6, 0.8, planned, hrp2_geometry().ankle_in_sole_m);
    schedule.enter_next(200);
    schedule.enter_next(320);
    tick = 320;
    est.sole_m = planned;
    est.cog_m = Eigen::Vector3d(0.0, planned[kLeft].y(), kComHeight_m);  // over the stance foot
    const Eigen::Vector3d target = schedule.landing_footprint().sole_m;
    reactive.start_swing(kRight, planned[kRight], target, stance_z_m, t(), schedule.current().ticks,
                         log.sink(t()));
  }

  double t() const { return static_cast<double>(tick) * kDt; }

  /// One tick with `contact_n` (the ground's or an obstacle's force on the swinging sole, world
  /// axes) on top of what the foot's own weight and commanded acceleration make the sensor read.
  Reaction step(const Eigen::Vector3d& contact_n) {
    const double m = hrp2_geometry().foot_mass_kg;
    const Eigen::Vector3d inertial =
        m * (Eigen::Vector3d(0.0, 0.0, -kG) - reactive.swing().state().acceleration_m_s2);
    const Eigen::Vector3d reading = inertial + contact_n;
    est.wrench[kRight].force_n = {reading.x(), reading.y(), reading.z()};
    est.wrench[kLeft].force_n = {0.0, 0.0, 500.0};
    est.sole_m[kRight] = reactive.command_m();
    const Reaction r = reactive.react({t(), &est, planned}, schedule, log.sink(t()));
    if (r.landed_foot < 0) reactive.advance(kRight, t());
    schedule.count_tick();
    ++tick;
    return r;
  }

  /// Ticks without contact until the foot is airborne (kSwing), at most `max_ticks`.
  void until_airborne(int max_ticks = 60) {
    for (int k = 0; k < max_ticks && reactive.swing_mode() != FootMode::kSwing; ++k)
      step(Eigen::Vector3d::Zero());
    ASSERT_EQ(reactive.swing_mode(), FootMode::kSwing);
  }

  ReactiveSwing reactive;
  WalkSchedule schedule;
  Estimate est;
  std::array<Eigen::Vector3d, 2> planned;
  std::uint64_t tick = 0;
  EventLog log;
};

// An obstacle in front of the toe pushes the sole back.
const Eigen::Vector3d kObstacle(-60.0, 0.0, 0.0);

TEST(ReactiveSwing, TheFootIsStiffWhileItStillCarriesWeight) {
  SwingRig rig;
  // Push-off: the sole still carries 300 N, with the friction of the push-off backward.
  for (int k = 0; k < 40; ++k) {
    rig.step(Eigen::Vector3d(-60.0, 0.0, 300.0));
    EXPECT_EQ(rig.reactive.swing_mode(), FootMode::kLiftOff) << k;
    EXPECT_EQ(rig.reactive.admittance_m(kRight), Eigen::Vector3d::Zero()) << k;
    EXPECT_FALSE(rig.log.has(EventKind::kHorizontalContact)) << k;
  }
  // Unloaded (and by now well clear of the ground): compliant at once.
  rig.step(Eigen::Vector3d(-60.0, 0.0, 0.0));
  EXPECT_EQ(rig.reactive.swing_mode(), FootMode::kSwing);
  EXPECT_LT(rig.reactive.admittance_m(kRight).x(), 0.0);  // it yields to the push
}

TEST(ReactiveSwing, AnUnloadedFootTurnsCompliantOnceItIsClearOfTheGround) {
  SwingRig rig;
  const double start_z = rig.planned[kRight].z();
  bool was_airborne = false;
  for (int k = 0; k < 60; ++k) {
    const bool clear = rig.reactive.swing().state().position_m.z() - start_z > 0.005;  // what react() sees
    rig.step(Eigen::Vector3d::Zero());
    EXPECT_EQ(rig.reactive.swing_mode(), clear || was_airborne ? FootMode::kSwing : FootMode::kLiftOff) << k;
    was_airborne = rig.reactive.swing_mode() == FootMode::kSwing;
  }
  EXPECT_TRUE(was_airborne);
}

TEST(ReactiveSwing, AHorizontalCollisionHoldsTheFootAndTheLandingMovesToWhereItStopped) {
  SwingRig rig;
  rig.until_airborne();
  const Eigen::Vector3d planned_target = rig.schedule.landing_footprint().sole_m;
  Reaction r;
  double stop_x = 0.0;
  for (int k = 0; k < 30 && !rig.log.has(EventKind::kHorizontalContact); ++k) {
    stop_x = rig.reactive.command_m().x();  // where the encoders see the sole this tick
    r = rig.step(kObstacle);
  }
  ASSERT_TRUE(rig.log.has(EventKind::kHorizontalContact));
  const Event& e = *rig.log.find(EventKind::kHorizontalContact);
  EXPECT_EQ(e.foot, kRight);
  EXPECT_EQ(e.axis, 0);
  EXPECT_GE(std::abs(e.value), 0.012);  // |x_c| >= x_contact of eq. (22)
  EXPECT_EQ(rig.reactive.swing_mode(), FootMode::kHeld);
  // Key component 2: the stop position goes to the plan at once.
  EXPECT_TRUE(r.replan);
  const Eigen::Vector3d& fp = rig.schedule.landing_footprint().sole_m;
  EXPECT_DOUBLE_EQ(fp.x(), stop_x);
  EXPECT_LT(fp.x(), planned_target.x() - 0.1);
  EXPECT_EQ(fp.y(), planned_target.y());
}

TEST(ReactiveSwing, WithoutSwingReplanACollisionIsDetectedButChangesNothing) {
  ReactiveParams rp;
  rp.swing_replan = false;
  SwingRig rig(rp);
  rig.until_airborne();
  const Eigen::Vector3d planned_target = rig.schedule.landing_footprint().sole_m;
  bool replan = false;
  for (int k = 0; k < 30 && !rig.log.has(EventKind::kHorizontalContact); ++k)
    replan = rig.step(kObstacle).replan || replan;
  ASSERT_TRUE(rig.log.has(EventKind::kHorizontalContact));
  EXPECT_FALSE(replan);
  EXPECT_EQ(rig.reactive.swing_mode(), FootMode::kSwing);
  EXPECT_EQ(rig.schedule.landing_footprint().sole_m, planned_target);
  EXPECT_EQ(rig.reactive.swing().target_m(), planned_target);
}

TEST(ReactiveSwing, WithoutPhaseGainsTheSwingFootDoesNotYieldAndNothingIsDetected) {
  ReactiveParams rp;
  rp.phase_gains = false;
  SwingRig rig(rp);
  rig.until_airborne();
  for (int k = 0; k < 30; ++k) {
    rig.step(kObstacle);
    EXPECT_FALSE(rig.log.has(EventKind::kHorizontalContact)) << k;
  }
  EXPECT_EQ(rig.reactive.admittance_m(kRight).x(), 0.0);
}

TEST(ReactiveSwing, ARearFootStoppedBehindTheStanceFootLandsNoFurtherBackThanReplanMinStep) {
  // The right foot swings from 0.25 m behind the left one to its side (footprint x = 0).
  SwingRig rig(ReactiveParams{}, Eigen::Vector3d(-0.25, -0.105, 0.0));
  rig.until_airborne();
  for (int k = 0; k < 30 && !rig.log.has(EventKind::kHorizontalContact); ++k) rig.step(kObstacle);
  ASSERT_TRUE(rig.log.has(EventKind::kHorizontalContact));
  EXPECT_LT(rig.reactive.command_m().x(), -0.2);  // it stopped far behind the stance foot ...
  // ... but the plan lands it replan_min_step_m (-0.05 m) along the swing from the stance foot.
  EXPECT_DOUBLE_EQ(rig.schedule.landing_footprint().sole_m.x(), rig.planned[kLeft].x() - 0.05);
}

TEST(ReactiveSwing, AReleaseFarFromTheLandingRetargetsTheFootAndDelaysTheLanding) {
  SwingRig rig;
  rig.until_airborne();
  const Eigen::Vector3d planned_target = rig.schedule.landing_footprint().sole_m;
  for (int k = 0; k < 30 && !rig.log.has(EventKind::kHorizontalContact); ++k) rig.step(kObstacle);
  ASSERT_TRUE(rig.log.has(EventKind::kHorizontalContact));
  const double t_contact = rig.t() - kDt;
  const double landing_before = rig.schedule.planned_landing_s();
  // The obstacle is gone (the foot was lifted over it): the springs bring x_c back, the
  // detector releases, more than controller.release.min_time_to_landing_s before the landing.
  Reaction r;
  for (int k = 0; k < 60 && !rig.log.has(EventKind::kHorizontalRelease); ++k)
    r = rig.step(Eigen::Vector3d::Zero());
  ASSERT_TRUE(rig.log.has(EventKind::kHorizontalRelease));
  const double t_release = rig.t() - kDt;
  ASSERT_GT(landing_before - t_release, 0.3);
  EXPECT_TRUE(r.replan);
  EXPECT_EQ(rig.reactive.swing_mode(), FootMode::kSwing);
  // Eq. (14): the planned footprint is within the speed limit, so the foot goes on to it.
  EXPECT_DOUBLE_EQ(rig.schedule.landing_footprint().sole_m.x(), planned_target.x());
  EXPECT_DOUBLE_EQ(rig.reactive.swing().target_m().x(), planned_target.x());
  // It lands later by the time it was held (at most controller.release.delay_max_s = 0.1 s); with the COG
  // over the stance foot the capture shift is zero and the footprint's y stays.
  const double held = std::min(0.1, t_release - t_contact);
  EXPECT_NEAR(rig.schedule.planned_landing_s() - landing_before, to_ticks(held) * kDt, 1e-12);
  EXPECT_NEAR(rig.reactive.swing().planned_landing_s(), rig.schedule.planned_landing_s(), 1e-12);
  EXPECT_NEAR(rig.schedule.landing_footprint().sole_m.y(), planned_target.y(), 1e-12);
}

// Held on both axes, the foot is free only when both are released: the first release retargets
// its own axis, the landing keeps its time (no delay for an axis' release while the other still
// holds the foot); the second is the foot's release and delays the landing by its held time.
TEST(ReactiveSwing, TheFootIsReleasedWhenItsLastHeldAxisIs) {
  ReleaseParams release;
  release.min_time_to_landing_s = 0.1;  // time for both releases before the deadline
  SwingRig rig(ReactiveParams{}, Eigen::Vector3d(0.0, -0.105, 0.0), 0.0, ClearanceParams{}, release);
  rig.until_airborne();
  // The obstacle's face pushes the sole back and sideways: both axes are stopped.
  const Eigen::Vector3d push(-60.0, 60.0, 0.0);
  for (int k = 0; k < 30 && !(rig.reactive.swing().horizontal_mode(0) != HorizontalMode::kTracking &&
                              rig.reactive.swing().horizontal_mode(1) != HorizontalMode::kTracking);
       ++k) {
    rig.step(push);
  }
  ASSERT_NE(rig.reactive.swing().horizontal_mode(0), HorizontalMode::kTracking);
  ASSERT_NE(rig.reactive.swing().horizontal_mode(1), HorizontalMode::kTracking);
  const double landing_before = rig.schedule.planned_landing_s();
  // The sideways push ends: y is released and tracks again, x still holds the foot, and the
  // landing keeps its time.
  for (int k = 0; k < 60 && rig.reactive.swing().horizontal_mode(1) != HorizontalMode::kTracking; ++k) {
    rig.step(kObstacle);
  }
  ASSERT_EQ(rig.reactive.swing().horizontal_mode(1), HorizontalMode::kTracking);
  const Event* y_release = rig.log.find(EventKind::kHorizontalRelease);
  ASSERT_NE(y_release, nullptr);
  EXPECT_EQ(y_release->axis, 1);
  EXPECT_EQ(rig.reactive.swing_mode(), FootMode::kHeld);
  EXPECT_EQ(rig.schedule.planned_landing_s(), landing_before);
  // Then x: the foot's release, the landing later (by the time x was held, at most 0.1 s).
  for (int k = 0; k < 60 && rig.reactive.swing_mode() == FootMode::kHeld; ++k) {
    rig.step(Eigen::Vector3d::Zero());
  }
  ASSERT_EQ(rig.reactive.swing_mode(), FootMode::kSwing);
  const Event* x_release = rig.log.find(EventKind::kHorizontalRelease);
  ASSERT_NE(x_release, nullptr);
  EXPECT_EQ(x_release->axis, 0);
  ASSERT_GT(landing_before - (rig.t() - kDt), release.min_time_to_landing_s);
  EXPECT_GT(rig.schedule.planned_landing_s(), landing_before);
  EXPECT_LE(rig.schedule.planned_landing_s() - landing_before, 0.1 + 1e-12);
}

TEST(ReactiveSwing, AReleaseWithTheCogDriftingOutwardMovesTheLandingOutward) {
  SwingRig rig;
  rig.est.cog_m.y() = 0.085;  // 2 cm inside the stance foot, toward the swing side
  rig.until_airborne();
  const Eigen::Vector3d planned_target = rig.schedule.landing_footprint().sole_m;
  for (int k = 0; k < 30 && !rig.log.has(EventKind::kHorizontalContact); ++k) rig.step(kObstacle);
  ASSERT_TRUE(rig.log.has(EventKind::kHorizontalContact));
  const double landing_before = rig.schedule.planned_landing_s();
  for (int k = 0; k < 60 && !rig.log.has(EventKind::kHorizontalRelease); ++k)
    rig.step(Eigen::Vector3d::Zero());
  ASSERT_TRUE(rig.log.has(EventKind::kHorizontalRelease));
  const double t_release = rig.t() - kDt;
  // The lateral DCM xi - p = -0.02 m (COG at rest) drifts as e^(w t) about the stance foot; the
  // delay adds (xi - p)(e^(w t_new) - e^(w t_old)); controller.release.capture_gain 0.3 of that, outward.
  const double w = std::sqrt(kG / kComHeight_m);
  const double t_new = rig.schedule.phase_end_s() - t_release;
  const double t_old = t_new - (rig.schedule.planned_landing_s() - landing_before);
  const double shift = std::max(-0.04, 0.3 * -0.02 * (std::exp(w * t_new) - std::exp(w * t_old)));
  ASSERT_LT(shift, 0.0);
  EXPECT_NEAR(rig.schedule.landing_footprint().sole_m.y(), planned_target.y() + shift, 1e-12);
  // The shift is this step's balance correction: the landing's offset from the plan leaves it out.
  const Eigen::Vector3d landed = rig.schedule.landing_footprint().sole_m;
  const Eigen::Vector3d offset = rig.reactive.on_landing(kRight, landed);
  EXPECT_NEAR(offset.y(), 0.0, 1e-12);
}

TEST(ReactiveSwing, AVerticalContactInTheDescentLandsTheFootAndEndsTheSingleSupport) {
  SwingRig rig;
  for (int k = 0; k < 100; ++k) rig.step(Eigen::Vector3d::Zero());
  ASSERT_EQ(rig.reactive.swing().vertical_phase(), VerticalPhase::kDescent);
  const Eigen::Vector3d sole = rig.reactive.command_m();
  const double t = rig.t();  // 0.2 s before the planned landing
  const Reaction r = rig.step(Eigen::Vector3d(0.0, 0.0, 100.0));
  EXPECT_EQ(r.landed_foot, kRight);
  EXPECT_EQ(r.landing_m, sole);  // where the encoders put it
  EXPECT_TRUE(r.replan);
  EXPECT_EQ(rig.reactive.swing_mode(), FootMode::kTouchdown);
  EXPECT_TRUE(rig.log.has(EventKind::kEarlyLanding));
  // Eq. (15): the single support ends after this tick; eq. (16) (kKeepRollingEnd): the next
  // double support is T_ds + 2 (T_land - T_contact) = 0.2 + 0.4 s.
  EXPECT_EQ(rig.schedule.current().ticks, 101);
  EXPECT_TRUE(rig.schedule.phase_over());
  EXPECT_EQ(rig.schedule.next()->ticks, to_ticks(0.2 + 2.0 * (2.3 - t)));
  EXPECT_EQ(rig.schedule.next()->ticks, 120);
}

// retreat_on_held_contact: held against an obstacle and coming down, the foot feels a vertical
// force above where it was stopped (the face's friction on its toe): not a landing; it retreats
// behind where it touched and keeps descending, and lands when it meets the ground later. Without
// the switch the same force lands it there.
TEST(ReactiveSwing, AHeldFootsVerticalContactAboveWhereItWasStoppedIsNotALanding) {
  const ReleaseParams release;  // the default: retreat_on_held_contact
  ASSERT_TRUE(release.retreat_on_held_contact);
  SwingRig rig(ReactiveParams{}, Eigen::Vector3d(0.0, -0.105, 0.0), 0.0, ClearanceParams{}, release);
  rig.until_airborne();
  double touched_x = 0.0;
  for (int k = 0; k < 30 && rig.reactive.swing_mode() != FootMode::kHeld; ++k) {
    touched_x = rig.reactive.command_m().x();
    rig.step(kObstacle);
  }
  ASSERT_EQ(rig.reactive.swing_mode(), FootMode::kHeld);
  const double touched_z = rig.est.sole_m[kRight].z();
  while (rig.reactive.swing().vertical_phase() == VerticalPhase::kLift) rig.step(kObstacle);
  ASSERT_EQ(rig.reactive.swing_mode(), FootMode::kHeld);  // before the deadline
  ASSERT_GT(rig.reactive.command_m().z(), touched_z + 0.01);
  const Eigen::Vector3d face(-60.0, 0.0, 100.0);  // the face pushes back and, by friction, up
  for (int k = 0; k < 10; ++k) EXPECT_LT(rig.step(face).landed_foot, 0) << k;
  EXPECT_EQ(rig.reactive.swing_mode(), FootMode::kSwing);  // retreating, no longer held
  EXPECT_DOUBLE_EQ(rig.reactive.swing().target_m().x(), touched_x - release.retreat_m);
  EXPECT_DOUBLE_EQ(rig.schedule.landing_footprint().sole_m.x(), touched_x - release.retreat_m);
  // Off the face, then on the ground: a landing.
  for (int k = 0; k < 10; ++k) rig.step(Eigen::Vector3d::Zero());
  Reaction r;
  for (int k = 0; k < 10 && r.landed_foot < 0; ++k) r = rig.step(Eigen::Vector3d(0.0, 0.0, 100.0));
  EXPECT_EQ(r.landed_foot, kRight);

  ReleaseParams off;
  off.retreat_on_held_contact = false;
  SwingRig lands(ReactiveParams{}, Eigen::Vector3d(0.0, -0.105, 0.0), 0.0, ClearanceParams{}, off);
  lands.until_airborne();
  for (int k = 0; k < 30 && lands.reactive.swing_mode() != FootMode::kHeld; ++k) lands.step(kObstacle);
  while (lands.reactive.swing().vertical_phase() == VerticalPhase::kLift) lands.step(kObstacle);
  Reaction r_off;
  for (int k = 0; k < 10 && r_off.landed_foot < 0; ++k) r_off = lands.step(face);
  EXPECT_EQ(r_off.landed_foot, kRight);
}

TEST(ReactiveSwing, AVerticalForceCountsOnlyOnceTheFootComesDown) {
  SwingRig rig;
  rig.until_airborne();
  // Rising (kLift): a vertical push is not a landing.
  while (rig.reactive.swing().vertical_phase() == VerticalPhase::kLift) {
    const Reaction r = rig.step(Eigen::Vector3d(0.0, 0.0, 100.0));
    ASSERT_EQ(r.landed_foot, -1);
    ASSERT_LT(rig.tick, 320u + 140u);
  }
  EXPECT_EQ(rig.reactive.swing_mode(), FootMode::kSwing);
  EXPECT_EQ(rig.schedule.current().ticks, 140);
  // Coming down: the same push is.
  const Reaction r = rig.step(Eigen::Vector3d(0.0, 0.0, 100.0));
  EXPECT_EQ(r.landed_foot, kRight);
}

TEST(ReactiveSwing, WithoutUpdateTimingAContactChangesNoPhase) {
  ReactiveParams rp;
  rp.update_timing = false;
  SwingRig rig(rp);
  for (int k = 0; k < 100; ++k) rig.step(Eigen::Vector3d::Zero());
  const Reaction r = rig.step(Eigen::Vector3d(0.0, 0.0, 100.0));
  EXPECT_EQ(r.landed_foot, -1);
  EXPECT_EQ(rig.schedule.current().ticks, 140);
  EXPECT_EQ(rig.schedule.next()->ticks, 40);
}

TEST(ReactiveSwing, TheSwingComesDownToTheMeanHeightOfTheFeet) {
  // The right foot lifts off at z = 0, the left stands 2 cm higher: the controller cannot see
  // the ground at the footprint, its feet have felt 0 and 0.02.
  SwingRig rig(ReactiveParams{}, Eigen::Vector3d(0.0, -0.105, 0.0), 0.02);
  EXPECT_NEAR(rig.reactive.swing().target_m().z(), 0.01, 1e-15);
  EXPECT_EQ(rig.schedule.landing_footprint().sole_m.z(), 0.0);  // the plan keeps its height
  // A landing's offset is measured from the footprint as the swing had it at lift-off.
  const Eigen::Vector3d offset = rig.reactive.on_landing(kRight, Eigen::Vector3d(0.27, -0.1, 0.004));
  EXPECT_NEAR((offset - Eigen::Vector3d(0.02, 0.005, -0.006)).norm(), 0.0, 1e-12);

  ClearanceParams plan_height;
  plan_height.landing_height_from_feet = false;
  SwingRig rig2(ReactiveParams{}, Eigen::Vector3d(0.0, -0.105, 0.0), 0.02, plan_height);
  EXPECT_EQ(rig2.reactive.swing().target_m().z(), 0.0);
}

}  // namespace
}  // namespace biped::controller

namespace biped::controller {
namespace {

// Observe-only (probe walks for biped tune): the detection runs and its decisions are logged, but
// nothing acts on them: the foot is not stopped, the landing does not move, a vertical contact
// does not end the single support.
TEST(ReactiveSwing, ObservingOnlyDetectsAndLogsButDoesNotAct) {
  ReactiveParams rp;
  rp.observe_only = true;
  SwingRig rig(rp);
  rig.until_airborne();
  const Eigen::Vector3d planned_target = rig.schedule.landing_footprint().sole_m;
  Reaction r;
  for (int k = 0; k < 30 && !rig.log.has(EventKind::kHorizontalContact); ++k) r = rig.step(kObstacle);
  ASSERT_TRUE(rig.log.has(EventKind::kHorizontalContact));
  EXPECT_TRUE(rig.reactive.detector(kRight).horizontal_contact(0));
  EXPECT_EQ(rig.reactive.swing_mode(), FootMode::kSwing);  // not held
  EXPECT_FALSE(r.replan);
  EXPECT_EQ(rig.schedule.landing_footprint().sole_m, planned_target);
  // The obstacle gone, the release is logged and changes nothing either.
  for (int k = 0; k < 40 && !rig.log.has(EventKind::kHorizontalRelease); ++k) r = rig.step(Eigen::Vector3d::Zero());
  EXPECT_TRUE(rig.log.has(EventKind::kHorizontalRelease));
  EXPECT_EQ(rig.schedule.landing_footprint().sole_m, planned_target);
  // In the descent a vertical contact is detected, no landing.
  while (rig.reactive.swing().vertical_phase() != VerticalPhase::kDescent) rig.step(Eigen::Vector3d::Zero());
  const int ticks = rig.schedule.current().ticks;
  for (int k = 0; k < 5; ++k) r = rig.step(Eigen::Vector3d(0.0, 0.0, 100.0));
  EXPECT_TRUE(rig.reactive.detector(kRight).vertical_contact());
  EXPECT_EQ(r.landed_foot, -1);
  EXPECT_NE(rig.reactive.swing_mode(), FootMode::kTouchdown);
  EXPECT_EQ(rig.schedule.current().ticks, ticks);
}

}  // namespace
}  // namespace biped::controller
