// Swing-foot motion of the paper's reactive collision handling (Section III): the horizontal
// minimum-velocity trajectory (eq. (11)), the stop trajectory on a horizontal collision
// (eq. (13)), the release retarget (eq. (14)), the vertical fifth-order profile with a
// constant-velocity descent before landing, the single-support timing update (eqs. (15)-(16))
// and the foot rolling (pivot vector and eqs. (6)-(7)).
//
// Pure mathematics: no clock, no file, no global, no heap allocation in any per-tick call.
// Times are seconds on the caller's time line (the controller's tick time); positions are
// metres in the world frame unless stated otherwise. The paper's exponentials e^t are taken
// with t in seconds (time constant 1 s), as printed.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include "robot/sensor_frame.h"

#include "base/param_schema.h"

namespace biped::controller {

/// Position, velocity and acceleration of one coordinate at one instant (m, m/s, m/s^2; or
/// rad, rad/s, rad/s^2 for angles).
struct AxisSample {
  double position_m = 0.0;
  double velocity_m_s = 0.0;
  double acceleration_m_s2 = 0.0;
};

// ---------------------------------------------------------------------------------------------
// Horizontal: minimum-velocity trajectory, eq. (11)
// ---------------------------------------------------------------------------------------------

/// The optimal trajectory of the virtual double integrator x'' = u minimising
/// J = int (x'^2 + u^2) dt (eq. (10) with q1 = 0, q2 = 1, r = 1) between (x0, v0) at local
/// time 0 and (x1, v1) at local time T. Its Euler-Lagrange equation is x'''' - x'' = 0, whose
/// general solution is eq. (11): x = C1 e^t + C2 e^-t + C3 t + C4. It is stored in the
/// equivalent, well-conditioned basis
///   x(tau) = x0 + v0 tau + a (cosh tau - 1) + b (sinh tau - tau),
/// (so C1 = (a + b)/2, C2 = (a - b)/2, C3 = v0 - b, C4 = x0 - a in local time), whose
/// functions are evaluated with series for small arguments so that a tiny T (the last ticks of
/// a swing) gives the cubic Hermite limit instead of cancellation.
class MinVelocityTrajectory {
 public:
  /// A trajectory resting at 0 with zero duration.
  MinVelocityTrajectory() = default;

  /// Solves the two-point boundary value problem. duration_s <= 0 (or below 1e-9 s) gives a
  /// degenerate trajectory that sits at (x1_m, v1_m_s).
  static MinVelocityTrajectory solve(double x0_m, double v0_m_s, double x1_m, double v1_m_s,
                                     double duration_s);

  /// Sample at local time tau_s (seconds since the start), from the closed form on [0, T]
  /// (tau < 0 is taken as 0); beyond T it holds exactly (x1, v1) with zero acceleration.
  AxisSample sample(double tau_s) const;

  /// Third derivative at local time tau_s (m/s^3), for checks of the Euler-Lagrange equation.
  double jerk(double tau_s) const;

  /// Duration T in seconds (0 for a degenerate trajectory).
  double duration_s() const { return duration_s_; }

 private:
  double x0_m_ = 0.0, v0_m_s_ = 0.0, x1_m_ = 0.0, v1_m_s_ = 0.0, duration_s_ = 0.0;
  double a_ = 0.0, b_ = 0.0;  // coefficients of (cosh - 1) and (sinh - tau), in m
};

/// One control tick of the horizontal trajectory regenerated from the current desired state
/// (x_m, v_m_s) to the target (target_m, zero velocity) reached after remaining_s seconds:
/// returns the state dt_s later. When dt_s >= remaining_s (last tick, or the end already
/// passed) it returns exactly the target with zero velocity and acceleration.
AxisSample min_velocity_step(double x_m, double v_m_s, double target_m, double remaining_s, double dt_s);

// ---------------------------------------------------------------------------------------------
// Stop on a horizontal collision, eqs. (12)-(13)
// ---------------------------------------------------------------------------------------------

/// The stop trajectory x(tau) = C1 e^tau + C2 tau + C3 from (x0_m, v0_m_s) at tau = 0 with
/// x'(stop_s) = 0 exactly: x'(tau) = v0 (e^stop - e^tau) / (e^stop - 1), evaluated with expm1.
/// For tau >= stop_s it holds x(stop_s) with zero velocity and acceleration. stop_s <= 0 holds
/// x0 at once.
AxisSample stop_trajectory_sample(double x0_m, double v0_m_s, double stop_s, double tau_s);

/// One control tick of the stop trajectory regenerated from the current state with
/// remaining_stop_s seconds left until zero velocity (the family is closed under a time shift,
/// so ticking it reproduces the single trajectory).
AxisSample stop_step(double x_m, double v_m_s, double remaining_stop_s, double dt_s);

// ---------------------------------------------------------------------------------------------
// Release retarget, eq. (14)
// ---------------------------------------------------------------------------------------------

/// New landing coordinate after a horizontal release: x_land if the average speed
/// |x_land - x_cur| / (t_land - t_cur) is within v_lim, else x_cur + v_lim (t_land - t_cur)
/// toward x_land. With no time left (t_land <= t_cur) the foot stays at x_cur.
double release_landing_target(double x_land_m, double x_cur_m, double t_land_s, double t_cur_s,
                              double v_lim_m_s);

// ---------------------------------------------------------------------------------------------
// Fifth-order polynomial segments (vertical motion, rolling pitch)
// ---------------------------------------------------------------------------------------------

/// Quintic from `from` at local time 0 to `to` at local time duration_s, sampled at tau_s
/// (clamped to [0, duration]; duration <= 0 gives `to`). Matches position, velocity and
/// acceleration at both ends.
AxisSample quintic_sample(const AxisSample& from, const AxisSample& to, double duration_s, double tau_s);

// ---------------------------------------------------------------------------------------------
// Swing foot generator (one step)
// ---------------------------------------------------------------------------------------------

/// Parameters of the swing-foot motion. Times in seconds, lengths in metres.
struct SwingParams {
  double dt_s = kControlPeriod_s;  ///< control period (the paper's dT); not a parameter-file key
  double swing_height_m = 0.035;
  double descent_speed_m_s = 0.25;
  double constant_descent_s = 0.06;
  double lift_fraction = 0.5;
  double horizontal_end_before_landing_s = 0.05;
  double stop_time_s = 0.05;
  double release_speed_limit_m_s = 2.0;
  double late_descent_limit_m = 0.05;

  /// Throws biped::InputError naming the field, its value and the allowed range.
  void validate() const;

  /// The parameter-file keys (controller.swing.*), each declared once (base/param_schema.h).
  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    using params::Range;
    v("swing_height_m", p.swing_height_m, Range::above(0.0, 0.3), "apex above the higher of the start and target soles");
    v("descent_speed_m_s", p.descent_speed_m_s, Range::above(0.0, 2.0),
      "constant vertical speed before (and after) the planned landing");
    v("constant_descent_s", p.constant_descent_s, {0.0, 1.0}, "duration of that constant-speed descent");
    v("lift_fraction", p.lift_fraction, {0.01, 0.99},
      "share of [lift-off, start of the constant descent] spent rising to the apex");
    v("horizontal_end_before_landing_s", p.horizontal_end_before_landing_s, {0.0, 1.0},
      "the horizontal motion ends this long before the planned landing (eq. (14) too); 0: at the landing");
    v("stop_time_s", p.stop_time_s, Range::above(0.0, 1.0), "t_stop of eq. (13): a stopped axis comes to rest in this time");
    v("release_speed_limit_m_s", p.release_speed_limit_m_s, Range::above(0.0, 5.0), "v_lim of eq. (14) after a release");
    v("late_descent_limit_m", p.late_descent_limit_m, {0.0, 0.3},
      "a late landing keeps descending down to this far below the planned height, then holds");
  }
};

/// The step a swing executes: sole positions in the world frame and absolute times.
struct SwingStep {
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();   ///< sole at lift-off
  Eigen::Vector3d target_m = Eigen::Vector3d::Zero();  ///< planned landing sole position
  double lift_off_s = 0.0;                             ///< lift-off time
  double landing_s = 0.7;                              ///< planned landing time
  /// Clearance over a known obstacle (one the foot was stopped by in its previous swing): the
  /// apex is at least min_apex_m high, and the foot moves horizontally only once it is at least
  /// horizontal_start_height_m high (or from the apex on). -infinity: no such constraint.
  double min_apex_m = -std::numeric_limits<double>::infinity();
  double horizontal_start_height_m = -std::numeric_limits<double>::infinity();
};

/// Desired sole state in the world frame.
struct SoleState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_m_s2 = Eigen::Vector3d::Zero();
};

/// What one horizontal axis (x or y) of the swing foot is doing.
enum class HorizontalMode {
  kTracking,  ///< minimum-velocity trajectory toward the landing target (eq. (11))
  kStopping,  ///< decelerating after a collision (eq. (13))
  kStopped,   ///< stopped, waiting for the release
  kFrozen,    ///< the foot has landed (vertical contact)
};

/// What the vertical axis of the swing foot is doing.
enum class VerticalPhase {
  kLift,      ///< quintic from the ground up to the apex
  kDescent,   ///< quintic from the apex to the start of the constant-velocity period
  kConstant,  ///< constant descent speed (before the planned landing, then late landing)
  kFrozen,    ///< the foot has landed
};

/// The swing foot of one step (paper Section III-B/C). Each tick the desired sole motion is
/// regenerated from the current desired state, so a new target or a collision is followed
/// smoothly. Call start() at lift-off, then advance() every tick with the tick time, and the
/// event methods when the detector reports something. No heap allocation after construction.
class SwingFootGenerator {
 public:
  /// Throws biped::InputError when params are invalid.
  explicit SwingFootGenerator(const SwingParams& params = SwingParams());

  /// Begins a swing: the sole rests at step.start_m at step.lift_off_s. A swing shorter than
  /// the constant-descent period and horizontal margin is compressed (each at most a quarter
  /// of the swing) instead of failing.
  void start(const SwingStep& step);

  /// Advances the desired sole state to time t_s (>= the current time; an earlier or equal
  /// time returns the current state unchanged) and returns it.
  const SoleState& advance(double t_s);

  /// Horizontal collision on axis 0 (x) or 1 (y): the axis starts the stop trajectory from its
  /// current desired state. Returns false (and does nothing) unless the axis was tracking.
  bool on_horizontal_contact(int axis);

  /// Release of a horizontal collision on axis 0 or 1 at time t_s: the landing target of that
  /// axis is recomputed with eq. (14) from the current desired position and the horizontal end
  /// time, and the axis tracks it again. Returns the full new landing target (world, m).
  /// Does nothing (returns the current target) unless the axis was stopping or stopped.
  Eigen::Vector3d on_horizontal_release(int axis, double t_s);

  /// Vertical contact (landing) at t_s: every axis freezes at its current desired position
  /// with zero velocity.
  void on_vertical_contact(double t_s);

  /// Moves the planned landing time (and the horizontal end time) one tick later, for the
  /// late-landing extension of eq. (15). The vertical descent continues at constant speed
  /// regardless.
  /// Moves the planned landing (and the end of the horizontal motion and of the descent) later
  /// by delay_s: the foot stays up longer (used after a release, for the time it was held).
  void delay_landing(double delay_s);
  void extend_one_tick();

  /// Overrides the landing target (for example a replanned footstep); the horizontal axes that
  /// are tracking follow it from their current state.
  void set_target(const Eigen::Vector3d& target_m);

  /// Current desired sole state.
  const SoleState& state() const { return state_; }
  /// Time of the current desired state (s).
  double time_s() const { return time_s_; }
  /// Current landing target (world, m).
  const Eigen::Vector3d& target_m() const { return step_.target_m; }
  /// Current planned landing time (s), including extensions.
  double planned_landing_s() const { return step_.landing_s; }
  /// Planned landing time at start() (s).
  double original_landing_s() const { return original_landing_s_; }
  /// Time at which the horizontal motion reaches the target (s).
  double horizontal_end_s() const { return horizontal_end_s_; }
  /// Mode of horizontal axis 0 (x) or 1 (y).
  HorizontalMode horizontal_mode(int axis) const { return horizontal_mode_[axis]; }
  /// Phase of the vertical motion.
  VerticalPhase vertical_phase() const { return vertical_phase_; }
  /// True after on_vertical_contact().
  bool landed() const { return vertical_phase_ == VerticalPhase::kFrozen; }
  /// Time of the vertical contact, if any (s).
  std::optional<double> contact_s() const { return contact_s_; }
  /// Lowest height the late-landing descent reaches (world z, m).
  double floor_height_m() const { return floor_height_m_; }
  /// The parameters in use.
  const SwingParams& params() const { return params_; }

 private:
  /// A tracking axis at rest (velocity v) holds while the foot rises to horizontal_start_height_m.
  bool holds_for_rise(double v) const {
    return state_.position_m.z() < step_.horizontal_start_height_m && vertical_phase_ == VerticalPhase::kLift && v == 0.0;
  }
  void advance_vertical(double dt_s);

  SwingParams params_;
  SwingStep step_;
  SoleState state_;
  double time_s_ = 0.0;
  double original_landing_s_ = 0.0;
  double horizontal_end_s_ = 0.0;
  double apex_s_ = 0.0;
  double constant_start_s_ = 0.0;
  double apex_height_m_ = 0.0;
  double constant_start_height_m_ = 0.0;
  double descent_speed_m_s_ = 0.0;
  double floor_height_m_ = 0.0;
  std::array<HorizontalMode, 2> horizontal_mode_{HorizontalMode::kTracking, HorizontalMode::kTracking};
  std::array<double, 2> stop_end_s_{0.0, 0.0};
  VerticalPhase vertical_phase_ = VerticalPhase::kLift;
  std::optional<double> contact_s_;
};

// ---------------------------------------------------------------------------------------------
// Single-support timing, eqs. (15)-(16)
// ---------------------------------------------------------------------------------------------

/// How the next double support is set after an early contact.
enum class NextDoubleSupportRule {
  /// Eq. (16) as printed: T_ds = 2 (T_land - T_contact) on an early contact. This makes the
  /// next double-support midpoint (the end of the rolling) fall on the original landing time.
  kPaperEq16,
  /// T_ds + 2 (T_land - T_contact): keeps the end of the rolling at the originally planned
  /// T_land + T_ds / 2, i.e. the rolling duration the text asks for.
  kKeepRollingEnd,
};

/// How the next double support is set after a late contact (after the planned landing).
enum class LateDoubleSupportRule {
  /// Eq. (16) as printed: T_ds unchanged.
  kPaperEq16,
  /// T_ds - 2 (T_contact - T_land): the weight goes to the late foot sooner by what the single
  /// support gained, twice (the mirror of kKeepRollingEnd). While the foot looked for the
  /// ground the COG kept going over the old stance foot; with the full T_ds its divergent
  /// component is far ahead of the new foot when the next single support begins.
  kShortenByTwiceTheDelay,
};

/// Parameters of the timing update.
struct SupportTimingParams {
  double dt_s = kControlPeriod_s;  ///< extension per tick (the paper's dT)
  NextDoubleSupportRule rule = NextDoubleSupportRule::kPaperEq16;
  /// Lower bound on the next double support after an early contact (0 = none).
  double min_next_double_support_s = 0.0;
  LateDoubleSupportRule late_rule = LateDoubleSupportRule::kPaperEq16;
  /// Lower bound on the next double support after a late contact (0 = none).
  double min_late_double_support_s = 0.0;
  /// A contact changes the next double support only when it comes more than this before
  /// (early) or after (late) the planned landing, s (>= 0).
  double early_tolerance_s = 1e-9;
  double late_tolerance_s = 1e-9;
  /// Throws biped::InputError naming the field, its value and the allowed range.
  void validate() const;
};

/// The timing of the current step (seconds; landing_s and planned_landing_s are absolute).
struct SupportTiming {
  double single_support_s = 0.7;       ///< T_ss of the current single support
  double landing_s = 0.7;              ///< T_land, the landing time (extended tick by tick)
  double next_double_support_s = 0.2;  ///< T_ds of the following double support
  double planned_landing_s = 0.7;      ///< T_land before any extension (eq. (16) compares with it)
};

/// What the timing update did.
enum class TimingChange {
  kNone,           ///< no contact yet, planned landing not reached
  kExtended,       ///< no contact at or after the planned landing: T_ss and T_land + dT
  kEarlyContact,   ///< contact before T_land: T_ss shortened, T_ds per the rule
  kOnTimeContact,  ///< contact exactly at T_land
  kLateContact,    ///< contact after T_land (caller did not extend): T_ss lengthened to it
};

/// Result of update_support_timing().
struct SupportTimingUpdate {
  SupportTiming timing;
  TimingChange change = TimingChange::kNone;
};

/// Eq. (15)/(16), called once per tick during single support. With contact_s set (the time a
/// vertical contact was detected): T_ss - (T_land - T_contact) and T_land = T_contact, the
/// next T_ds by params.rule when the contact comes more than early_tolerance_s before
/// planned_landing_s, by params.late_rule when more than late_tolerance_s after it. Without
/// contact, at or after T_land (now_s >= T_land): T_ss + dT and T_land + dT. Otherwise
/// unchanged.
SupportTimingUpdate update_support_timing(const SupportTiming& timing, double now_s,
                                          std::optional<double> contact_s,
                                          const SupportTimingParams& params);

// ---------------------------------------------------------------------------------------------
// Foot rolling, eqs. (6)-(7)
// ---------------------------------------------------------------------------------------------

/// Pitch of the foot rolling about its pivot (rad, about the sole's y axis; positive pitches
/// the toe down, i.e. heel up). 0 disables a knot.
struct RollingParams {
  double toe_off_pitch_rad = 0.0;
  double heel_strike_pitch_rad = 0.0;
  /// Throws biped::InputError naming the field, its value and the allowed range.
  void validate() const;

  /// The parameter-file keys (controller.rolling.*), each declared once (base/param_schema.h).
  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    v("toe_off_pitch_rad", p.toe_off_pitch_rad, {0.0, 0.8}, "sole pitch at lift-off, about the toe (+ toe down); 0: flat");
    v("heel_strike_pitch_rad", p.heel_strike_pitch_rad, {-0.8, 0.0}, "sole pitch at touch-down, about the heel (- toe up); 0: flat");
  }
};

/// Knot times of the rolling (s): flat at roll_start_s (middle of the previous double support),
/// toe-off pitch at lift_off_s, heel-strike pitch at touch_down_s, flat again at roll_end_s
/// (middle of the next double support).
struct RollingTiming {
  double roll_start_s = -0.1;
  double lift_off_s = 0.0;
  double touch_down_s = 0.7;
  double roll_end_s = 0.8;
};

/// Rolling pitch at time t_s: three rest-to-rest fifth-order segments through the knots
/// (0 -> toe-off -> heel-strike -> 0), flat outside [roll_start, roll_end].
AxisSample rolling_pitch(double t_s, const RollingTiming& timing, const RollingParams& params);

/// The rolling rotation cR_sole for a pitch angle (rotation about y).
Eigen::Matrix3d rolling_rotation(double pitch_rad);

/// Pivot vector x_pivot (sole frame, m): the toe point until lift-off, moving to the heel
/// point along the minimum-velocity profile of eq. (11) during [lift_off_s, touch_down_s], the
/// heel point afterwards.
Eigen::Vector3d pivot_vector(double t_s, double lift_off_s, double touch_down_s,
                             const Eigen::Vector3d& toe_m, const Eigen::Vector3d& heel_m);

/// Desired ankle position (world, m) and attitude (world).
struct AnklePose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

/// Eqs. (6)-(7): x_ankle = x_sole + wR_c (p - cR_sole p) + x_c + wR_c cR_sole x_sole->ankle,
/// R_ankle = wR_c cR_sole. sole_m, admittance_m in the world frame; pivot_m and
/// sole_to_ankle_m in the (unrolled) sole frame, whose axes are the world's as in the paper.
AnklePose ankle_from_sole(const Eigen::Vector3d& sole_m, const Eigen::Vector3d& pivot_m,
                          const Eigen::Matrix3d& c_R_sole, const Eigen::Vector3d& admittance_m,
                          const Eigen::Matrix3d& w_R_c, const Eigen::Vector3d& sole_to_ankle_m);

}  // namespace biped::controller
