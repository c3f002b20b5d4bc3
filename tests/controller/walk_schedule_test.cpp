// Tests of controller/walk_schedule: the footstep plan and the phases built from WalkPlanParams,
// the single support's end on a detected contact with eq. (16) as ReactiveParams::timing()
// applies it (early: T_ds + 2 (T_land - T_contact); late beyond the tolerance: T_ds - 2 delay),
// a release's delay of the landing, the ZMP plan handed to the pattern generator and the
// durations the telemetry reports. Expected values are worked out by hand from the parameters.
#include "controller/walk_schedule.h"

#include <gtest/gtest.h>

#include "controller/walking_params.h"
#include "robot/sensor_frame.h"

namespace biped::controller {
namespace {

constexpr double kDt = kControlPeriod_s;

// HRP-2's ankle joint in its sole frame (foot_geometry_test checks the model gives these): the
// sole centre is 15.3 mm ahead of the ankle and 10 mm outward of it.
const std::array<Eigen::Vector3d, 2> kAnkleInSole{Eigen::Vector3d(-0.0153, 0.01, 0.105),
                                                  Eigen::Vector3d(-0.0153, -0.01, 0.105)};
// Initial soles 0.20 m apart (ankles 0.18 m apart); the plan asks for 0.19 m between the ankles.
const std::array<Eigen::Vector3d, 2> kFeet{Eigen::Vector3d(0.0, -0.1, 0.0), Eigen::Vector3d(0.0, 0.1, 0.0)};

WalkPlanParams walk(int steps, int first_swing_foot = kRight) {
  WalkPlanParams w;
  w.enabled = true;
  w.steps = steps;
  w.step_lengths_m = {0.2, 0.3};
  w.step_width_m = 0.19;
  w.first_swing_foot = first_swing_foot;
  return w;  // start 1.0 s, single support 0.7 s, double support 0.2 s
}

// A schedule of `steps` steps in the first single support: stand 200 ticks, first shift 0.6 s
// (120 ticks), the single support entered at tick 320 (its planned landing at 460 * 5 ms = 2.3 s).
WalkSchedule in_first_single_support(int steps) {
  WalkSchedule s;
  s.build(walk(steps), 0.6, 0.8, kFeet, kAnkleInSole);
  s.enter_next(200);
  s.enter_next(320);
  return s;
}

void run_ticks(WalkSchedule& s, int n) {
  for (int k = 0; k < n; ++k) s.count_tick();
}

SupportTimingParams controller_timing() { return ReactiveParams{}.timing(kDt); }

TEST(WalkSchedule, FootprintsFollowTheStepLengthsAndTheAnkleWidth) {
  WalkSchedule s;
  s.build(walk(3, kLeft), 0.6, 0.8, kFeet, kAnkleInSole);
  const auto& fp = s.footprints();
  ASSERT_EQ(fp.size(), 2u + 3u + 1u);  // initial stance, 3 footprints, closing step
  EXPECT_EQ(fp[0].foot, kRight);
  EXPECT_EQ(fp[1].foot, kLeft);
  EXPECT_TRUE(fp[0].sole_m.isApprox(kFeet[kRight]));
  // The left foot swings first; lengths 0.2, then 0.3 repeated; the closing step brings the
  // right foot beside the left one.
  EXPECT_EQ(fp[2].foot, kLeft);
  EXPECT_EQ(fp[3].foot, kRight);
  EXPECT_EQ(fp[4].foot, kLeft);
  EXPECT_EQ(fp[5].foot, kRight);
  EXPECT_NEAR(fp[2].sole_m.x(), 0.2, 1e-12);
  EXPECT_NEAR(fp[3].sole_m.x(), 0.5, 1e-12);
  EXPECT_NEAR(fp[4].sole_m.x(), 0.8, 1e-12);
  EXPECT_NEAR(fp[5].sole_m.x(), 0.8, 1e-12);
  // Ankles at +-0.095 m about the initial midpoint: the left sole centre 10 mm further out
  // than its ankle, the right one 10 mm further out too.
  EXPECT_NEAR(fp[2].sole_m.y(), 0.105, 1e-12);
  EXPECT_NEAR(fp[3].sole_m.y(), -0.105, 1e-12);
  EXPECT_NEAR((fp[2].sole_m + kAnkleInSole[kLeft]).y() - (fp[3].sole_m + kAnkleInSole[kRight]).y(), 0.19,
              1e-12);
  EXPECT_EQ(fp[4].sole_m.z(), 0.0);
  EXPECT_NEAR(s.planned_distance_m(), 0.8, 1e-12);
}

TEST(WalkSchedule, PhasesAlternateFromTheFirstShiftToTheFinalStand) {
  WalkSchedule s;
  s.build(walk(3, kLeft), 0.6, 0.8, kFeet, kAnkleInSole);
  const auto& ph = s.phases();
  ASSERT_EQ(ph.size(), 2u + 2u * 4u + 1u);
  EXPECT_EQ(ph[0].type, WalkPhase::kStand);
  EXPECT_EQ(ph[0].ticks, 200);
  EXPECT_EQ(ph[1].type, WalkPhase::kDoubleSupport);
  EXPECT_EQ(ph[1].ticks, 120);
  const int swing[4] = {kLeft, kRight, kLeft, kRight};
  for (int k = 0; k < 4; ++k) {
    const WalkPhaseSpec& ss = ph[static_cast<std::size_t>(2 + 2 * k)];
    const WalkPhaseSpec& ds = ph[static_cast<std::size_t>(3 + 2 * k)];
    EXPECT_EQ(ss.type, WalkPhase::kSingleSupport);
    EXPECT_EQ(ss.ticks, 140);
    EXPECT_EQ(ss.swing_foot, swing[k]);
    EXPECT_EQ(ss.footprint, 2 + k);
    EXPECT_EQ(ds.type, WalkPhase::kDoubleSupport);
    EXPECT_EQ(ds.ticks, k == 3 ? 160 : 40);  // the final shift after the closing step
  }
  EXPECT_EQ(ph.back().type, WalkPhase::kStand);
  // Walking through every phase ends in the final stand, and only there.
  for (std::size_t i = 0; i + 1 < ph.size(); ++i) {
    EXPECT_FALSE(s.finished());
    s.enter_next(1000 + i);
  }
  EXPECT_TRUE(s.finished());
  EXPECT_FALSE(s.phase_over());
}

TEST(WalkSchedule, WithoutAWalkTheRobotStandsForever) {
  WalkPlanParams w;  // enabled = false
  WalkSchedule s;
  s.build(w, 0.6, 0.8, kFeet, kAnkleInSole);
  ASSERT_EQ(s.phases().size(), 1u);
  EXPECT_EQ(s.current().type, WalkPhase::kStand);
  EXPECT_EQ(s.footprints().size(), 2u);
  run_ticks(s, 100000);
  EXPECT_FALSE(s.phase_over());
  EXPECT_FALSE(s.finished());
  EXPECT_EQ(s.swing_foot(), -1);
}

TEST(WalkSchedule, ASingleSupportIsTimedFromTheTickItWasEntered) {
  WalkSchedule s = in_first_single_support(2);
  EXPECT_EQ(s.swing_foot(), kRight);
  EXPECT_EQ(s.landing_footprint().foot, kRight);
  EXPECT_NEAR(s.phase_start_s(), 1.6, 1e-12);
  EXPECT_NEAR(s.phase_end_s(), 2.3, 1e-12);
  EXPECT_NEAR(s.planned_landing_s(), 2.3, 1e-12);
  run_ticks(s, 139);
  EXPECT_FALSE(s.phase_over());
  s.count_tick();
  EXPECT_TRUE(s.phase_over());
  EXPECT_EQ(s.ticks_past_planned_landing(), 0);
  // No landing at the planned end: one tick more (eq. (15)), the planned landing stays.
  s.extend_by_one_tick();
  EXPECT_EQ(s.current().ticks, 141);
  EXPECT_EQ(s.ticks_past_planned_landing(), 1);
  EXPECT_NEAR(s.planned_landing_s(), 2.3, 1e-12);
  EXPECT_NEAR(s.phase_end_s(), 2.305, 1e-12);
}

TEST(WalkSchedule, AnEarlyContactEndsTheSingleSupportAndLengthensTheNextDoubleSupport) {
  WalkSchedule s = in_first_single_support(2);
  run_ticks(s, 100);  // tick 420: 0.2 s before the planned landing
  s.end_single_support(420 * kDt, controller_timing());
  // The single support ends after this tick.
  EXPECT_EQ(s.current().ticks, 101);
  s.count_tick();
  EXPECT_TRUE(s.phase_over());
  // kKeepRollingEnd: T_ds + 2 (T_land - T_contact) = 0.2 + 2 x 0.2 = 0.6 s.
  EXPECT_EQ(s.next()->ticks, 120);
  EXPECT_EQ(s.phases()[4].ticks, 140);  // the following single support is not touched
}

TEST(WalkSchedule, TheEarlyContactRuleIsTheOneTheTimingParametersName) {
  // The same contact with eq. (16) as printed (2 (T_land - T_contact) = 0.4 s): the schedule
  // applies the rule it is given, and the controller's (above) is not this one.
  SupportTimingParams paper = controller_timing();
  paper.rule = NextDoubleSupportRule::kPaperEq16;
  WalkSchedule s = in_first_single_support(2);
  run_ticks(s, 100);
  s.end_single_support(420 * kDt, paper);
  EXPECT_EQ(s.next()->ticks, 80);
}

TEST(WalkSchedule, AContactOneTickEarlyIsEarlyAndOneOnTimeKeepsTheDoubleSupport) {
  {
    WalkSchedule s = in_first_single_support(2);
    run_ticks(s, 139);  // the last planned tick, 5 ms before the landing
    s.end_single_support(459 * kDt, controller_timing());
    EXPECT_EQ(s.current().ticks, 140);
    EXPECT_EQ(s.next()->ticks, 42);  // 0.2 + 2 x 0.005
  }
  {
    WalkSchedule s = in_first_single_support(2);
    run_ticks(s, 140);
    s.extend_by_one_tick();  // the contact comes on the first extended tick, at T_land
    s.end_single_support(460 * kDt, controller_timing());
    EXPECT_EQ(s.current().ticks, 141);
    EXPECT_EQ(s.next()->ticks, 40);
  }
}

TEST(WalkSchedule, ALateContactShortensTheNextDoubleSupportByTwiceTheDelay) {
  {
    // 45 ms late (beyond landing_time_tolerance_s = 30 ms): 0.2 - 2 x 0.045 = 0.11 s.
    WalkSchedule s = in_first_single_support(2);
    run_ticks(s, 140);
    for (int k = 0; k < 10; ++k) s.extend_by_one_tick();
    run_ticks(s, 9);
    s.end_single_support(469 * kDt, controller_timing());
    EXPECT_EQ(s.current().ticks, 150);
    EXPECT_EQ(s.next()->ticks, 22);
  }
  {
    // 10 ms late: within the tolerance, the planned double support.
    WalkSchedule s = in_first_single_support(2);
    run_ticks(s, 140);
    s.extend_by_one_tick();
    s.extend_by_one_tick();
    run_ticks(s, 2);
    s.end_single_support(462 * kDt, controller_timing());
    EXPECT_EQ(s.next()->ticks, 40);
  }
  {
    // 0.245 s late: 0.2 - 0.49 < 0, the floor min_late_double_support_s = 0.01 s.
    WalkSchedule s = in_first_single_support(2);
    run_ticks(s, 140);
    for (int k = 0; k < 50; ++k) s.extend_by_one_tick();
    run_ticks(s, 49);
    s.end_single_support(509 * kDt, controller_timing());
    EXPECT_EQ(s.next()->ticks, 2);
  }
}

TEST(WalkSchedule, DelayLandingMovesThePlannedLanding) {
  WalkSchedule s = in_first_single_support(2);
  run_ticks(s, 50);
  s.delay_landing(10);
  EXPECT_EQ(s.current().ticks, 150);
  EXPECT_NEAR(s.planned_landing_s(), 2.35, 1e-12);
  EXPECT_NEAR(s.phase_end_s(), 2.35, 1e-12);
  EXPECT_EQ(s.ticks_past_planned_landing(), 0);
  // A contact at the landing planned before the delay is now 50 ms early: 0.2 + 0.1 s.
  run_ticks(s, 90);
  s.end_single_support(460 * kDt, controller_timing());
  EXPECT_EQ(s.current().ticks, 141);
  EXPECT_EQ(s.next()->ticks, 60);
}

TEST(WalkSchedule, TheClosingStepKeepsTheFinalShift) {
  WalkSchedule s;
  s.build(walk(2), 0.6, 0.8, kFeet,
          kAnkleInSole);  // stand, shift, SS, DS, SS, DS, SS (closing), final shift, stand
  for (int i = 0; i < 6; ++i) s.enter_next(static_cast<std::uint64_t>(100 * (i + 1)));
  ASSERT_EQ(s.index(), 6u);
  ASSERT_EQ(s.current().type, WalkPhase::kSingleSupport);
  run_ticks(s, 60);
  s.end_single_support(660 * kDt, controller_timing());
  EXPECT_EQ(s.current().ticks, 61);
  EXPECT_EQ(s.next()->ticks, 160);
}

TEST(WalkSchedule, ShiftingFollowingFootprintsLeavesTheCurrentAndEarlierOnes) {
  WalkSchedule s = in_first_single_support(3);
  const std::vector<Footprint> before = s.footprints();
  s.shift_following_footprints(Eigen::Vector2d(0.01, -0.02));
  const auto& fp = s.footprints();
  for (std::size_t k = 0; k < fp.size(); ++k) {
    const Eigen::Vector3d d = fp[k].sole_m - before[k].sole_m;
    if (k <= 2) {
      EXPECT_EQ(d.norm(), 0.0) << k;
    } else {
      EXPECT_NEAR(d.x(), 0.01, 1e-15) << k;
      EXPECT_NEAR(d.y(), -0.02, 1e-15) << k;
      EXPECT_EQ(d.z(), 0.0) << k;
    }
  }
}

// The planned ZMP under a sole centred at (x, y): 15.3 mm back to the ankle, 10 mm forward, the
// ankle's 10 mm lateral offset plus 5 mm inward.
const ZmpAnchor kAnchor{kAnkleInSole, 0.01, 0.005};
Eigen::Vector2d under_right(double x) { return Eigen::Vector2d(x - 0.0053, -0.105 + 0.01 + 0.005); }
Eigen::Vector2d under_left(double x) { return Eigen::Vector2d(x - 0.0053, 0.105 - 0.01 - 0.005); }

void expect_phase(const ZmpPhase& z, double duration_s, const Eigen::Vector2d& from,
                  const Eigen::Vector2d& to, int k) {
  EXPECT_NEAR(z.duration_s, duration_s, 1e-12) << "phase " << k;
  EXPECT_NEAR((z.zmp_start_m - from).norm(), 0.0, 1e-12) << "phase " << k;
  EXPECT_NEAR((z.zmp_end_m - to).norm(), 0.0, 1e-12) << "phase " << k;
}

TEST(WalkSchedule, ZmpPlanPutsTheZmpUnderTheStanceFootAndRestsAfterTheLookahead) {
  WalkSchedule s;
  s.build(walk(3), 0.6, 0.8, kFeet, kAnkleInSole);
  // Feet already at the planned width (the plan's start as the controller would hand it).
  const std::array<Eigen::Vector3d, 2> feet{Eigen::Vector3d(0.0, -0.105, 0.0),
                                            Eigen::Vector3d(0.0, 0.105, 0.0)};
  ZmpPhasePlan plan;
  s.zmp_plan(feet, kAnchor, 2, 0.5, plan);
  const Eigen::Vector2d mid0 = 0.5 * (under_right(0.0) + under_left(0.0));
  // Right lands at 0.2, left at 0.5; the third single support is beyond the look-ahead.
  ASSERT_EQ(plan.phase_count, 7u);
  EXPECT_EQ(plan.elapsed_in_first_phase_s, 0.0);
  expect_phase(plan.phases[0], 1.0, mid0, mid0, 0);                          // stand
  expect_phase(plan.phases[1], 0.6, mid0, under_left(0.0), 1);               // to the stance foot
  expect_phase(plan.phases[2], 0.7, under_left(0.0), under_left(0.0), 2);    // right swings
  expect_phase(plan.phases[3], 0.2, under_left(0.0), under_right(0.2), 3);   // to the new stance
  expect_phase(plan.phases[4], 0.7, under_right(0.2), under_right(0.2), 4);  // left swings
  expect_phase(plan.phases[5], 0.2, under_right(0.2), under_left(0.5), 5);
  // Terminal rest of final_shift_s between the feet where the look-ahead leaves them.
  const Eigen::Vector2d rest = 0.5 * (under_right(0.2) + under_left(0.5));
  expect_phase(plan.phases[6], 0.5, under_left(0.5), rest, 6);
  EXPECT_NEAR((plan.final_zmp_m - rest).norm(), 0.0, 1e-12);
}

TEST(WalkSchedule, ZmpPlanToTheEndOfTheWalkEndsWithTheFinalShift) {
  WalkSchedule s = in_first_single_support(2);
  run_ticks(s, 30);
  const std::array<Eigen::Vector3d, 2> feet{Eigen::Vector3d(0.0, -0.105, 0.0),
                                            Eigen::Vector3d(0.0, 0.105, 0.0)};
  ZmpPhasePlan plan;
  s.zmp_plan(feet, kAnchor, 12, 0.5, plan);
  // SS (right), DS, SS (left), DS, SS (closing, right), final shift; no extra rest.
  ASSERT_EQ(plan.phase_count, 6u);
  EXPECT_NEAR(plan.elapsed_in_first_phase_s, 0.15, 1e-12);
  expect_phase(plan.phases[0], 0.7, under_left(0.0), under_left(0.0), 0);
  expect_phase(plan.phases[4], 0.7, under_left(0.5), under_left(0.5), 4);
  const Eigen::Vector2d rest = 0.5 * (under_right(0.5) + under_left(0.5));
  expect_phase(plan.phases[5], 0.8, under_left(0.5), rest, 5);
  EXPECT_NEAR((plan.final_zmp_m - rest).norm(), 0.0, 1e-12);
}

TEST(WalkSchedule, ComingSupportDurationsFollowTheUpdates) {
  WalkSchedule s;
  s.build(walk(2), 0.6, 0.8, kFeet, kAnkleInSole);
  auto d = s.coming_support_durations_s();
  EXPECT_NEAR(d[0], 0.7, 1e-12);
  EXPECT_NEAR(d[1], 0.2, 1e-12);
  s.enter_next(200);
  s.enter_next(320);
  run_ticks(s, 100);
  s.end_single_support(420 * kDt, controller_timing());
  d = s.coming_support_durations_s();
  EXPECT_NEAR(d[0], 0.505, 1e-12);
  EXPECT_NEAR(d[1], 0.6, 1e-12);
  for (int i = 0; i < 4; ++i) s.enter_next(static_cast<std::uint64_t>(1000 + i));  // closing single support
  ASSERT_EQ(s.current().type, WalkPhase::kSingleSupport);
  d = s.coming_support_durations_s();
  EXPECT_NEAR(d[0], 0.7, 1e-12);
  EXPECT_NEAR(d[1], 0.8, 1e-12);
  s.enter_next(2000);  // final shift: no single support follows
  d = s.coming_support_durations_s();
  EXPECT_EQ(d[0], 0.0);
  EXPECT_EQ(d[1], 0.0);
}

}  // namespace
}  // namespace biped::controller
