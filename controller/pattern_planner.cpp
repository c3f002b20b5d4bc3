#include "controller/pattern_planner.h"

namespace biped::controller {
namespace {
// The part of d beyond a dead band of +-band (0 inside it).
double beyond(double d, double band) { return d > band ? d - band : (d < -band ? d + band : 0.0); }
}  // namespace

PatternPlanner::PatternPlanner(const PatternPlannerParams& params)
    : params_(params), pg_(params.pattern, Eigen::Vector2d::Zero()) {}

void PatternPlanner::start(const Eigen::Vector2d& cog_m) { pg_ = PatternGenerator(params_.pattern, cog_m); }

void PatternPlanner::replan(const WalkSchedule& schedule, const std::array<Eigen::Vector3d, 2>& feet) {
  schedule.zmp_plan(feet, params_.anchor, params_.lookahead_steps, params_.final_shift_s, plan_);
  pg_.replan(plan_);
}

void PatternPlanner::reset_to_measured(const Eigen::Vector3d& cog_m, const Eigen::Vector2d& cog_vel_m_s) {
  const IdealSample ideal = pg_.ideal_at(pg_.time_s());
  const FeedbackState& e = pg_.feedback_state();
  FeedbackState delta = FeedbackState::Zero();
  for (int i = 0; i < 2; ++i) {
    delta(0, i) = beyond(cog_m[i] - (ideal.cog_m[i] + e(0, i)), params_.measured_state_band_m);
    delta(1, i) = beyond(cog_vel_m_s[i] - (ideal.cog_vel_m_s[i] + e(1, i)), params_.measured_state_band_m_s);
  }
  pg_.add_to_feedback_state(params_.measured_state_gain * delta);
}

}  // namespace biped::controller
