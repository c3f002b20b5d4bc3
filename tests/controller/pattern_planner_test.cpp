// Tests of controller/pattern_planner: the reset of the reference COG to the measured one at a
// landing (only the part of the error beyond the dead bands, times the gain, measured from the
// reference the generator has now: ideal + feedback), and the replan from the walk schedule with
// the planner's look-ahead and terminal rest.
#include "controller/pattern_planner.h"

#include <gtest/gtest.h>

namespace biped::controller {
namespace {

PatternPlannerParams params(double gain = 1.0, double band_m = 0.003, double band_m_s = 0.0) {
  PatternPlannerParams p;
  p.measured_state_gain = gain;
  p.measured_state_band_m = band_m;
  p.measured_state_band_m_s = band_m_s;
  return p;
}

// Without a plan the ideal COG rests where the planner started; a reset's effect is then the
// feedback state alone.
const Eigen::Vector2d kStart(0.01, 0.0);

TEST(PatternPlanner, ErrorsInsideTheDeadBandsAreLeftToTheStabilizer) {
  PatternPlanner p(params(1.0, 0.003, 0.02));
  p.start(kStart);
  p.reset_to_measured(Eigen::Vector3d(0.01 + 0.0029, -0.0029, 0.8), Eigen::Vector2d(0.019, -0.019));
  EXPECT_EQ(p.generator().feedback_state(), FeedbackState::Zero());
}

TEST(PatternPlanner, ErrorsBeyondTheDeadBandsMoveTheReferenceByGainTimesTheExcess) {
  PatternPlanner p(params(0.5, 0.003, 0.01));
  p.start(kStart);
  // COG 13 mm ahead and 20 mm right of the reference, 0.05 m/s faster forward, 5 mm/s sideways.
  p.reset_to_measured(Eigen::Vector3d(0.01 + 0.013, -0.02, 0.8), Eigen::Vector2d(0.05, -0.005));
  const FeedbackState& e = p.generator().feedback_state();
  EXPECT_NEAR(e(0, 0), 0.5 * (0.013 - 0.003), 1e-15);
  EXPECT_NEAR(e(0, 1), 0.5 * (-0.02 + 0.003), 1e-15);
  EXPECT_NEAR(e(1, 0), 0.5 * (0.05 - 0.01), 1e-15);
  EXPECT_EQ(e(1, 1), 0.0);
  EXPECT_EQ(e(2, 0), 0.0);  // the ZMP is not reset
  EXPECT_EQ(e(2, 1), 0.0);
  // The pattern's reference COG of this tick carries the reset.
  const PatternGeneratorOutput out = p.step(ConvexPolygon());
  EXPECT_NEAR(out.ref_cog_m.x(), 0.01 + 0.005, 1e-15);
  EXPECT_NEAR(out.ref_cog_m.y(), -0.0085, 1e-15);
  EXPECT_NEAR(out.ref_cog_vel_m_s.x(), 0.02, 1e-15);
}

TEST(PatternPlanner, TheErrorIsMeasuredFromTheCurrentReference) {
  // Gain 1: after one reset the reference is at the band's edge; the same measurement again
  // moves nothing.
  PatternPlanner p(params(1.0, 0.003, 0.0));
  p.start(kStart);
  const Eigen::Vector3d cog(0.03, 0.01, 0.8);
  p.reset_to_measured(cog, Eigen::Vector2d(0.1, 0.0));
  const FeedbackState once = p.generator().feedback_state();
  EXPECT_NEAR(once(0, 0), 0.017, 1e-15);
  EXPECT_NEAR(once(0, 1), 0.007, 1e-15);
  EXPECT_NEAR(once(1, 0), 0.1, 1e-15);
  p.reset_to_measured(cog, Eigen::Vector2d(0.1, 0.0));
  EXPECT_NEAR((p.generator().feedback_state() - once).norm(), 0.0, 1e-15);
}

// HRP-2's ankles in their sole frames (foot_geometry_test), the controller's ZMP offsets.
const std::array<Eigen::Vector3d, 2> kAnkleInSole{Eigen::Vector3d(-0.0153, 0.01, 0.105),
                                                  Eigen::Vector3d(-0.0153, -0.01, 0.105)};
const std::array<Eigen::Vector3d, 2> kFeet{Eigen::Vector3d(0.0, -0.105, 0.0),
                                           Eigen::Vector3d(0.0, 0.105, 0.0)};

WalkSchedule two_steps() {
  WalkPlanParams w;
  w.enabled = true;
  w.steps = 2;
  w.step_lengths_m = {0.25};
  WalkSchedule s;
  s.build(w, 0.6, 0.8, kFeet, kAnkleInSole);  // footprints: right 0.25, left 0.5, right 0.5 (closing)
  return s;
}

TEST(PatternPlanner, ReplanCoversTheLookaheadThenRestsForTheFinalShift) {
  PatternPlannerParams pp = params();
  pp.anchor = {kAnkleInSole, 0.01, 0.005};
  pp.lookahead_steps = 1;
  pp.final_shift_s = 0.5;
  PatternPlanner p(pp);
  p.start(Eigen::Vector2d(-0.0053, 0.0));
  p.replan(two_steps(), kFeet);
  // Stand 1.0 s, first shift 0.6 s, the right foot's single support 0.7 s and double support
  // 0.2 s, then the terminal rest of 0.5 s between the right foot at 0.25 and the left at 0.
  EXPECT_NEAR(p.generator().plan_end_time_s(), 3.0, 1e-12);
  EXPECT_NEAR(p.generator().final_zmp_m().x(), 0.125 - 0.0053, 1e-12);
  EXPECT_NEAR(p.generator().final_zmp_m().y(), 0.0, 1e-12);
}

TEST(PatternPlanner, ReplanToTheEndOfTheWalkEndsWithTheFeetSideBySide) {
  PatternPlannerParams pp = params();
  pp.anchor = {kAnkleInSole, 0.01, 0.005};
  pp.lookahead_steps = 4;
  pp.final_shift_s = 0.5;  // not used: the walk's own final shift (0.8 s) ends the plan
  PatternPlanner p(pp);
  p.start(Eigen::Vector2d(-0.0053, 0.0));
  p.replan(two_steps(), kFeet);
  EXPECT_NEAR(p.generator().plan_end_time_s(), 1.0 + 0.6 + 3 * 0.7 + 2 * 0.2 + 0.8, 1e-12);
  EXPECT_NEAR(p.generator().final_zmp_m().x(), 0.5 - 0.0053, 1e-12);
  EXPECT_NEAR(p.generator().final_zmp_m().y(), 0.0, 1e-12);
}

}  // namespace
}  // namespace biped::controller
