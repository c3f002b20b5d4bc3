// The footstep plan and the walking phases: which foot lands where, and when each support phase
// begins and ends. The one place that changes the phases: the components report what happened
// (a landing detected, a release that delays the landing, a swing that runs past its planned
// end) through the methods below, and the schedule decides what that does to the phases.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "controller/pattern_generator.h"
#include "controller/swing_trajectory.h"
#include "controller/walking_params.h"

namespace biped::controller {

/// Walking phase of the state machine (logged as Telemetry::phase).
enum class WalkPhase : int { kStand = 0, kDoubleSupport = 1, kSingleSupport = 2 };

/// One support phase of the walk, in control ticks.
struct WalkPhaseSpec {
  WalkPhase type = WalkPhase::kStand;
  int ticks = 0;             ///< duration in control ticks (may change online)
  int swing_foot = -1;       ///< single support: the swinging foot
  int footprint = -1;        ///< single support: index of the footprint the swing foot lands on
};

/// A planned foot placement: which foot, where its sole centre lands (world, m).
struct Footprint {
  int foot = 0;
  Eigen::Vector3d sole_m = Eigen::Vector3d::Zero();
};

/// Where the planned ZMP sits under a foot: ahead of the ankle and toward the other foot.
struct ZmpAnchor {
  std::array<Eigen::Vector3d, 2> ankle_in_sole_m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double forward_offset_m = 0.0;  ///< ControllerParams::zmp_forward_offset_m
  double inward_offset_m = 0.0;   ///< ControllerParams::zmp_inward_offset_m
  /// The planned ZMP (world x, y) under `foot` with its sole centre at `sole_m`.
  Eigen::Vector2d point(int foot, const Eigen::Vector3d& sole_m) const;
};

/// Seconds to control ticks (rounded).
int to_ticks(double seconds);

class WalkSchedule {
 public:
  /// The plan of `walk` from the initial soles `feet` (right, left): the initial stance, one
  /// footprint per step, the closing step; a stand, the first shift, single and double supports,
  /// the final shift, a stand. Without a walk: one endless stand.
  void build(const WalkPlanParams& walk, double first_shift_s, double final_shift_s,
             const std::array<Eigen::Vector3d, 2>& feet, const std::array<Eigen::Vector3d, 2>& ankle_in_sole_m);

  const std::vector<Footprint>& footprints() const { return footprints_; }
  const std::vector<WalkPhaseSpec>& phases() const { return phases_; }
  const WalkPhaseSpec& current() const { return phases_[index_]; }
  std::size_t index() const { return index_; }
  /// Ticks since the current phase began.
  int tick_in_phase() const { return tick_in_phase_; }
  /// The swing foot of the current single support, -1 in any other phase.
  int swing_foot() const { return current().type == WalkPhase::kSingleSupport ? current().swing_foot : -1; }
  /// The phase after the current one, or nullptr at the end.
  const WalkPhaseSpec* next() const { return index_ + 1 < phases_.size() ? &phases_[index_ + 1] : nullptr; }
  /// True in the last phase (the final stand) of a walk.
  bool finished() const { return index_ + 1 == phases_.size() && phases_.size() > 1; }
  /// The current phase has used its ticks and another one follows.
  bool phase_over() const { return tick_in_phase_ >= current().ticks && index_ + 1 < phases_.size(); }

  /// Enters the next phase at control tick `tick`.
  void enter_next(std::uint64_t tick);
  /// Counts one tick of the current phase (after the tick's work).
  void count_tick() { ++tick_in_phase_; }

  // Single support timing (key component 2, eqs. (15)-(16)), in seconds of controller time.
  /// When the current phase began.
  double phase_start_s() const;
  /// When the current phase ends as scheduled now.
  double phase_end_s() const;
  /// The current single support's landing as planned at lift-off (plus release delays).
  double planned_landing_s() const;
  /// Ticks the current single support has run beyond its planned landing.
  int ticks_past_planned_landing() const { return current().ticks - planned_ss_ticks_; }
  /// No landing at the planned end: one more tick of single support (eq. (15), T_ss + dT).
  void extend_by_one_tick() { ++phases_[index_].ticks; }
  /// A release: the landing comes `ticks` later (planned landing included).
  void delay_landing(int ticks);
  /// A landing detected at `now_s`: the single support ends after this tick (eq. (15)) and the
  /// following double support is sized by eq. (16) (SupportTimingParams).
  void end_single_support(double now_s, const SupportTimingParams& timing);

  // Footprints.
  /// The footprint the current single support lands on.
  Footprint& landing_footprint() { return footprints_[static_cast<std::size_t>(current().footprint)]; }
  const Footprint& landing_footprint() const { return footprints_[static_cast<std::size_t>(current().footprint)]; }
  /// The footprints after the current landing move by `delta_xy` (the plan follows the feet).
  void shift_following_footprints(const Eigen::Vector2d& delta_xy);
  /// x of the final feet's midpoint minus the initial one, m.
  double planned_distance_m() const;

  /// The ZMP plan for the pattern generator: the coming phases with the feet at `feet` (current
  /// planned soles), up to `lookahead_steps` single supports, then a rest of `final_shift_s`
  /// between the feet.
  void zmp_plan(const std::array<Eigen::Vector3d, 2>& feet, const ZmpAnchor& anchor, int lookahead_steps,
                double final_shift_s, ZmpPhasePlan& plan) const;

  /// The durations of the next single support and of the double support after it, s (0: none).
  std::array<double, 2> coming_support_durations_s() const;

 private:
  std::vector<Footprint> footprints_;
  std::vector<WalkPhaseSpec> phases_;
  std::size_t index_ = 0;
  int tick_in_phase_ = 0;
  int start_tick_ = 0;
  int planned_ss_ticks_ = 0;  ///< the current single support as planned at lift-off (plus release delays)
};

}  // namespace biped::controller
