// Terrain adaptation: what the controller does, beyond the paper, when a foot lands on ground
// the plan did not expect (it is blind to the terrain). A landing off the planned height or time
// starts a landing phase (the sole turns flat on the rim it rests on, about that rim, and keeps
// the angle it settles at); such a foot, or an on-plan one whose loaded sole then tilts, gets
// softer damping gains until its lift-off (phase-dependent gains, key component 1); a loaded
// sole resting flat follows the ground's orientation (ground following); the foot that landed
// last reaches down when it should carry weight and does not touch. The stabilizer calls these
// at fixed points of its foot damping control. Each part is its own parameter group
// (LandingParams, OffPlanParams, GroundFollowParams) with its switch; with phase_gains off only
// the ground following acts.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "controller/foot_geometry.h"
#include "controller/state_estimator.h"
#include "controller/walking_params.h"

namespace biped::controller {

/// Roll and pitch of a foot's damping rotation (or the angle it holds), rad.
using RollPitch = std::array<double, 2>;

class TerrainAdaptation {
 public:
  TerrainAdaptation(const ReactiveParams& reactive, const LandingParams& landing, const OffPlanParams& off_plan,
                    const GroundFollowParams& ground_follow, const StabilizerParams& stabilizer, const FootGeometry& geometry);

  /// `foot` touched down at `t_s`; `unexpected`: off the planned height or time (beyond the
  /// landing tolerances). Returns whether it landed off the plan (needs phase_gains).
  bool on_landing(int foot, bool unexpected, double t_s);
  /// Whether the landing test of on_landing() finds a landing at `height_error_m` (landed minus
  /// planned) and `time_error_s` off the plan.
  bool unexpected(double height_error_m, double time_error_s) const;

  /// The foot is in its landing phase (after an off-plan landing).
  bool in_landing_phase(int foot) const { return feet_[static_cast<std::size_t>(foot)].landing_ticks_left > 0; }
  bool landed_off_plan(int foot) const { return feet_[static_cast<std::size_t>(foot)].off_plan; }
  /// In the landing phase a sole touches from this vertical force on (ReactiveParams::vertical_release_n).
  double landing_touch_force_n() const { return rp_.vertical_release_n; }

  /// An on-plan landing whose loaded sole tilts within the window: off the plan from now on.
  void check_tilt(int foot, double t_s, double fz_n, double weight_n, bool swinging, StateEstimator& estimator);
  /// A supporting foot that should carry weight but does not touch the ground (it bounced off at
  /// touch-down, or the ground is lower than where it stopped) is lowered (`sole_z_m`).
  void settle(int foot, double force_ref_n, bool swinging, double fz_n, int last_landed_foot, double& sole_z_m);

  /// Landing phase, edge damping: a centre of pressure on the sole's rim (not where the
  /// stabilizer's reference is) turns the sole toward that edge until it is flat.
  void edge_damping(int foot, double fz_n, const Eigen::Vector2d& cop_sole_m, const Eigen::Vector2d& desired_zmp_m,
                    const Eigen::Vector2d& cop_ref_m, const Eigen::Vector3d& sole_m, RollPitch& damping) const;
  /// Counts a tick of the landing phase; at its end the angle reached becomes the one held.
  void count_landing_tick(int foot, const RollPitch& damping, RollPitch& hold);
  /// The edge damping turns the sole about the point it rests on (the centre of pressure at the
  /// first loaded tick of the landing), not about its centre: the sole centre moves.
  void turn_about_rest_point(int foot, const Eigen::Vector2d& cop_sole_m, const RollPitch& damping_before,
                             const RollPitch& damping, Eigen::Vector3d& sole_m);

  /// The foot damping gain D_R (eq. (18)) of `foot`: softer off the plan, softer still tilted.
  double damping_gain_nms_rad(int foot) const;
  /// The force difference damping D_z while either foot landed off the plan.
  double force_difference_damping_ns_m() const;
  /// Ground following of a loaded stance sole (turns the damping and the held angle toward the
  /// ground's orientation, with a lead while the sole tips).
  void follow_ground(int foot, std::uint64_t tick, double fz_n, double weight_n, const Eigen::Vector2d& cop_sole_m,
                     StateEstimator& estimator, RollPitch& damping, RollPitch& hold);

 private:
  struct Foot {
    int landing_ticks_left = 0;  ///< landing phase ticks remaining
    bool off_plan = false;       ///< the last landing was off the plan (or tilted after it)
    bool tilted = false;         ///< ... an on-plan landing whose sole tilted
    double touch_time_s = 0.0;
    int unsupported_ticks = 0;   ///< ticks a supporting foot has not touched the ground
    // The rest point of the landing's edge damping.
    bool rest_valid = false;
    Eigen::Vector3d rest_point_m = Eigen::Vector3d::Zero();  ///< sole frame
    RollPitch rest_start_rad{};  ///< damping angles at the first rest
    Eigen::Vector3d rest_shift_m = Eigen::Vector3d::Zero();  ///< applied so far
    // Ground following: the sole's roll and pitch at the tick it was last followed, and that
    // tick (its rotation per tick drives the lead; -2: never).
    Eigen::Vector2d follow_ground_rad = Eigen::Vector2d::Zero();
    std::int64_t follow_tick = -2;
  };

  /// The off-plan gains apply to this foot.
  bool off_plan_gains(const Foot& ft) const { return off_plan_.enabled && ft.off_plan; }

  ReactiveParams rp_;
  LandingParams landing_;
  OffPlanParams off_plan_;
  GroundFollowParams gf_;
  StabilizerParams sp_;
  FootGeometry geometry_;
  std::array<Foot, 2> feet_{};
};

}  // namespace biped::controller
