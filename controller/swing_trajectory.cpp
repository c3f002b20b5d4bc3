#include "controller/swing_trajectory.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "base/input_error.h"

namespace biped::controller {
namespace {

// Times closer than this are the same instant (tick times are sums of 5 ms steps).
constexpr double kTimeTolerance_s = 1e-9;

// Throws InputError unless lo (<|<=) value (<|<=) hi. Written so that NaN fails.
void check_range(const char* owner, const char* field, double value, double lo, bool lo_open, double hi,
                 bool hi_open) {
  const bool lo_ok = lo_open ? value > lo : value >= lo;
  const bool hi_ok = hi_open ? value < hi : value <= hi;
  if (lo_ok && hi_ok) return;
  std::ostringstream msg;
  msg << owner << "." << field << " = " << value << " is outside the allowed range " << (lo_open ? "(" : "[")
      << lo << ", " << hi << (hi_open ? ")" : "]");
  throw InputError(msg.str());
}

// cosh(t) - 1, accurate for small t.
double cosh_m1(double t) {
  const double s = std::sinh(0.5 * t);
  return 2.0 * s * s;
}

// sinh(t) - t, by its series for |t| < 1 (no cancellation), directly otherwise.
double sinh_m_t(double t) {
  if (std::abs(t) >= 1.0) return std::sinh(t) - t;
  const double t2 = t * t;
  double term = t * t2 / 6.0;
  double sum = term;
  for (int k = 1; k <= 10; ++k) {
    term *= t2 / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
    sum += term;
  }
  return sum;
}

// u cosh(u) - sinh(u) = sum_{k>=1} 2k u^(2k+1) / (2k+1)!, by the series for |u| < 1.
double u_cosh_m_sinh(double u) {
  if (std::abs(u) >= 1.0) return u * std::cosh(u) - std::sinh(u);
  const double u2 = u * u;
  double f = u * u2 / 6.0;  // u^(2k+1) / (2k+1)! for k = 1
  double sum = 2.0 * f;
  for (int k = 1; k <= 10; ++k) {
    f *= u2 / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
    sum += 2.0 * (k + 1) * f;
  }
  return sum;
}

AxisSample hold(double position) { return AxisSample{position, 0.0, 0.0}; }

}  // namespace

// ---------------------------------------------------------------------------------------------

MinVelocityTrajectory MinVelocityTrajectory::solve(double x0_m, double v0_m_s, double x1_m, double v1_m_s,
                                                   double duration_s) {
  MinVelocityTrajectory traj;
  traj.x0_m_ = x0_m;
  traj.v0_m_s_ = v0_m_s;
  traj.x1_m_ = x1_m;
  traj.v1_m_s_ = v1_m_s;
  if (!(duration_s > kTimeTolerance_s)) {
    traj.duration_s_ = 0.0;
    traj.x0_m_ = x1_m;
    traj.v0_m_s_ = v1_m_s;
    return traj;
  }
  const double T = duration_s;
  traj.duration_s_ = T;
  // x(T) - x0 - v0 T = a c(T) + b s(T);  x'(T) - v0 = a sinh(T) + b c(T).
  const double c = cosh_m1(T);
  const double s = sinh_m_t(T);
  const double S = std::sinh(T);
  const double r1 = x1_m - x0_m - v0_m_s * T;
  const double r2 = v1_m_s - v0_m_s;
  // det = c^2 - s S = 4 sinh(T/2) (u cosh u - sinh u), u = T/2: ~ T^4 / 12 without cancellation.
  const double det = 4.0 * std::sinh(0.5 * T) * u_cosh_m_sinh(0.5 * T);
  traj.a_ = (r1 * c - s * r2) / det;
  traj.b_ = (c * r2 - S * r1) / det;
  return traj;
}

AxisSample MinVelocityTrajectory::sample(double tau_s) const {
  if (duration_s_ <= 0.0) return AxisSample{x1_m_, v1_m_s_, 0.0};
  if (tau_s > duration_s_) return AxisSample{x1_m_, v1_m_s_, 0.0};
  const double t = std::max(tau_s, 0.0);
  const double ch = std::cosh(t), sh = std::sinh(t), c = cosh_m1(t);
  AxisSample out;
  out.position_m = x0_m_ + v0_m_s_ * t + a_ * c + b_ * sinh_m_t(t);
  out.velocity_m_s = v0_m_s_ + a_ * sh + b_ * c;
  out.acceleration_m_s2 = a_ * ch + b_ * sh;
  return out;
}

double MinVelocityTrajectory::jerk(double tau_s) const {
  if (duration_s_ <= 0.0 || tau_s > duration_s_) return 0.0;
  const double t = std::max(tau_s, 0.0);
  return a_ * std::sinh(t) + b_ * std::cosh(t);
}

AxisSample min_velocity_step(double x_m, double v_m_s, double target_m, double remaining_s, double dt_s) {
  if (dt_s >= remaining_s - kTimeTolerance_s) return hold(target_m);
  return MinVelocityTrajectory::solve(x_m, v_m_s, target_m, 0.0, remaining_s).sample(dt_s);
}

// ---------------------------------------------------------------------------------------------

AxisSample stop_trajectory_sample(double x0_m, double v0_m_s, double stop_s, double tau_s) {
  if (!(stop_s > kTimeTolerance_s)) return hold(x0_m);
  // x'(t) = C1 e^t + C2 with x'(0) = v0, x'(stop) = 0: C1 = -v0 / (e^stop - 1), C2 = -C1 e^stop.
  const double em1 = std::expm1(stop_s);
  const double e_stop = em1 + 1.0;
  const double t = std::clamp(tau_s, 0.0, stop_s);
  AxisSample out;
  out.position_m = x0_m + v0_m_s * (e_stop * t - std::expm1(t)) / em1;
  if (t >= stop_s) {
    out.velocity_m_s = 0.0;
    out.acceleration_m_s2 = 0.0;
  } else {
    out.velocity_m_s = v0_m_s * (em1 - std::expm1(t)) / em1;
    out.acceleration_m_s2 = -v0_m_s * std::exp(t) / em1;
  }
  return out;
}

AxisSample stop_step(double x_m, double v_m_s, double remaining_stop_s, double dt_s) {
  if (dt_s >= remaining_stop_s - kTimeTolerance_s) {
    return stop_trajectory_sample(x_m, v_m_s, remaining_stop_s, remaining_stop_s);
  }
  return stop_trajectory_sample(x_m, v_m_s, remaining_stop_s, dt_s);
}

// ---------------------------------------------------------------------------------------------

double release_landing_target(double x_land_m, double x_cur_m, double t_land_s, double t_cur_s,
                              double v_lim_m_s) {
  const double remaining = t_land_s - t_cur_s;
  if (!(remaining > kTimeTolerance_s)) return x_cur_m;
  const double distance = x_land_m - x_cur_m;
  if (std::abs(distance / remaining) <= v_lim_m_s) return x_land_m;
  return x_cur_m + std::copysign(v_lim_m_s * remaining, distance);
}

// ---------------------------------------------------------------------------------------------

AxisSample quintic_sample(const AxisSample& from, const AxisSample& to, double duration_s, double tau_s) {
  if (!(duration_s > kTimeTolerance_s) || tau_s >= duration_s) return to;
  if (tau_s <= 0.0) return from;
  const double T = duration_s;
  const double p0 = from.position_m, v0 = from.velocity_m_s, a0 = from.acceleration_m_s2;
  // In normalised time s = tau / T: p = p0 + v0 T s + a0 T^2 s^2 / 2 + c3 s^3 + c4 s^4 + c5 s^5.
  const double h = to.position_m - p0 - v0 * T - 0.5 * a0 * T * T;
  const double dv = (to.velocity_m_s - v0 - a0 * T) * T;
  const double da = (to.acceleration_m_s2 - a0) * T * T;
  const double c3 = 10.0 * h - 4.0 * dv + 0.5 * da;
  const double c4 = -15.0 * h + 7.0 * dv - da;
  const double c5 = 6.0 * h - 3.0 * dv + 0.5 * da;
  const double s = tau_s / T;
  const double s2 = s * s, s3 = s2 * s;
  AxisSample out;
  out.position_m = p0 + v0 * tau_s + 0.5 * a0 * tau_s * tau_s + s3 * (c3 + s * (c4 + s * c5));
  out.velocity_m_s = v0 + a0 * tau_s + s2 * (3.0 * c3 + s * (4.0 * c4 + s * 5.0 * c5)) / T;
  out.acceleration_m_s2 = a0 + s * (6.0 * c3 + s * (12.0 * c4 + s * 20.0 * c5)) / (T * T);
  return out;
}

// ---------------------------------------------------------------------------------------------

void SwingParams::validate() const {
  const char* o = "SwingParams";
  check_range(o, "dt_s", dt_s, 0.0, true, 0.1, false);
  params::check(*this, o);
  if (!(descent_speed_m_s * constant_descent_s < swing_height_m)) {
    std::ostringstream msg;
    msg << "SwingParams: descent_speed_m_s * constant_descent_s = " << descent_speed_m_s * constant_descent_s
        << " m must be below swing_height_m = " << swing_height_m
        << " m (the constant-velocity period must start below the apex)";
    throw InputError(msg.str());
  }
}

SwingFootGenerator::SwingFootGenerator(const SwingParams& params) : params_(params) {
  params_.validate();
  start(SwingStep());
}

void SwingFootGenerator::start(const SwingStep& step) {
  step_ = step;
  original_landing_s_ = step.landing_s;
  const double duration = std::max(step.landing_s - step.lift_off_s, 0.0);
  const double t_const = std::min(params_.constant_descent_s, 0.25 * duration);
  const double margin = std::min(params_.horizontal_end_before_landing_s, 0.25 * duration);
  horizontal_end_s_ = step.landing_s - margin;
  constant_start_s_ = step.landing_s - t_const;
  apex_s_ = step.lift_off_s + params_.lift_fraction * (constant_start_s_ - step.lift_off_s);
  descent_speed_m_s_ = params_.descent_speed_m_s;
  apex_height_m_ = std::max(std::max(step.start_m.z(), step.target_m.z()) + params_.swing_height_m, step.min_apex_m);
  constant_start_height_m_ = step.target_m.z() + descent_speed_m_s_ * t_const;
  floor_height_m_ = step.target_m.z() - params_.late_descent_limit_m;
  state_ = SoleState();
  state_.position_m = step.start_m;
  time_s_ = step.lift_off_s;
  horizontal_mode_ = {HorizontalMode::kTracking, HorizontalMode::kTracking};
  stop_end_s_ = {0.0, 0.0};
  vertical_phase_ = VerticalPhase::kLift;
  contact_s_.reset();
}

const SoleState& SwingFootGenerator::advance(double t_s) {
  const double dt = t_s - time_s_;
  if (!(dt > 0.0)) return state_;
  for (int axis = 0; axis < 2; ++axis) {
    const double x = state_.position_m[axis];
    const double v = state_.velocity_m_s[axis];
    AxisSample next = hold(x);
    switch (horizontal_mode_[axis]) {
      case HorizontalMode::kTracking:
        // Over a known obstacle the foot first rises clear of it.
        if (holds_for_rise(v)) break;
        next = min_velocity_step(x, v, step_.target_m[axis], horizontal_end_s_ - time_s_, dt);
        break;
      case HorizontalMode::kStopping: {
        const double remaining = stop_end_s_[axis] - time_s_;
        next = stop_step(x, v, remaining, dt);
        if (dt >= remaining - kTimeTolerance_s) horizontal_mode_[axis] = HorizontalMode::kStopped;
        break;
      }
      case HorizontalMode::kStopped:
      case HorizontalMode::kFrozen:
        break;
    }
    state_.position_m[axis] = next.position_m;
    state_.velocity_m_s[axis] = next.velocity_m_s;
    state_.acceleration_m_s2[axis] = next.acceleration_m_s2;
  }
  advance_vertical(dt);
  time_s_ = t_s;
  return state_;
}

void SwingFootGenerator::advance_vertical(double dt_s) {
  double now = time_s_;
  double left = dt_s;
  AxisSample z{state_.position_m.z(), state_.velocity_m_s.z(), state_.acceleration_m_s2.z()};
  // At most one pass through each phase: the loop ends in kConstant or kFrozen at the latest.
  for (int guard = 0; guard < 4 && left > 0.0; ++guard) {
    if (vertical_phase_ == VerticalPhase::kLift || vertical_phase_ == VerticalPhase::kDescent) {
      const bool lift = vertical_phase_ == VerticalPhase::kLift;
      const double end_s = lift ? apex_s_ : constant_start_s_;
      const AxisSample end = lift ? AxisSample{apex_height_m_, 0.0, 0.0}
                                  : AxisSample{constant_start_height_m_, -descent_speed_m_s_, 0.0};
      const double remaining = end_s - now;
      if (left < remaining - kTimeTolerance_s) {
        z = quintic_sample(z, end, remaining, left);
        left = 0.0;
      } else {
        z = end;
        left -= std::max(remaining, 0.0);
        now = end_s;
        vertical_phase_ = lift ? VerticalPhase::kDescent : VerticalPhase::kConstant;
        if (left <= kTimeTolerance_s) left = 0.0;
      }
    } else if (vertical_phase_ == VerticalPhase::kConstant) {
      // Analytic in time from the start of the period, so extensions and ticks add no drift.
      const double t_end = now + left;
      const double height = constant_start_height_m_ - descent_speed_m_s_ * (t_end - constant_start_s_);
      if (height > floor_height_m_) {
        z = AxisSample{height, -descent_speed_m_s_, 0.0};
      } else {
        z = hold(floor_height_m_);
      }
      left = 0.0;
    } else {  // kFrozen
      z = hold(z.position_m);
      left = 0.0;
    }
  }
  state_.position_m.z() = z.position_m;
  state_.velocity_m_s.z() = z.velocity_m_s;
  state_.acceleration_m_s2.z() = z.acceleration_m_s2;
}

bool SwingFootGenerator::on_horizontal_contact(int axis) {
  if (axis < 0 || axis > 1 || horizontal_mode_[axis] != HorizontalMode::kTracking) return false;
  horizontal_mode_[axis] = HorizontalMode::kStopping;
  stop_end_s_[axis] = time_s_ + params_.stop_time_s;
  return true;
}

Eigen::Vector3d SwingFootGenerator::on_horizontal_release(int axis, double t_s) {
  if (axis < 0 || axis > 1) return step_.target_m;
  const HorizontalMode mode = horizontal_mode_[axis];
  if (mode != HorizontalMode::kStopping && mode != HorizontalMode::kStopped) return step_.target_m;
  step_.target_m[axis] = release_landing_target(step_.target_m[axis], state_.position_m[axis], horizontal_end_s_,
                                                t_s, params_.release_speed_limit_m_s);
  horizontal_mode_[axis] = HorizontalMode::kTracking;
  return step_.target_m;
}

void SwingFootGenerator::on_vertical_contact(double t_s) {
  if (landed()) return;
  contact_s_ = t_s;
  vertical_phase_ = VerticalPhase::kFrozen;
  horizontal_mode_ = {HorizontalMode::kFrozen, HorizontalMode::kFrozen};
  state_.velocity_m_s.setZero();
  state_.acceleration_m_s2.setZero();
}

void SwingFootGenerator::delay_landing(double delay_s) {
  if (!(delay_s > 0.0) || landed()) return;
  step_.landing_s += delay_s;
  horizontal_end_s_ += delay_s;
  if (vertical_phase_ == VerticalPhase::kLift || vertical_phase_ == VerticalPhase::kDescent) constant_start_s_ += delay_s;
  if (vertical_phase_ == VerticalPhase::kLift) apex_s_ += delay_s;
}

void SwingFootGenerator::extend_one_tick() {
  step_.landing_s += params_.dt_s;
  horizontal_end_s_ += params_.dt_s;
}

void SwingFootGenerator::set_target(const Eigen::Vector3d& target_m) {
  step_.target_m.x() = target_m.x();
  step_.target_m.y() = target_m.y();
  if (vertical_phase_ == VerticalPhase::kLift || vertical_phase_ == VerticalPhase::kDescent) {
    const double t_const = step_.landing_s - constant_start_s_;
    step_.target_m.z() = target_m.z();
    apex_height_m_ = std::max(apex_height_m_, target_m.z() + params_.swing_height_m);
    constant_start_height_m_ = target_m.z() + descent_speed_m_s_ * t_const;
    floor_height_m_ = target_m.z() - params_.late_descent_limit_m;
  }
}

// ---------------------------------------------------------------------------------------------

void SupportTimingParams::validate() const {
  const char* o = "SupportTimingParams";
  check_range(o, "dt_s", dt_s, 0.0, true, 0.1, false);
  check_range(o, "min_next_double_support_s", min_next_double_support_s, 0.0, false, 2.0, false);
  check_range(o, "min_late_double_support_s", min_late_double_support_s, 0.0, false, 2.0, false);
  check_range(o, "early_tolerance_s", early_tolerance_s, 0.0, false, 1.0, false);
  check_range(o, "late_tolerance_s", late_tolerance_s, 0.0, false, 1.0, false);
  if (rule != NextDoubleSupportRule::kPaperEq16 && rule != NextDoubleSupportRule::kKeepRollingEnd) {
    throw InputError("SupportTimingParams.rule has an unknown value (expected kPaperEq16 or kKeepRollingEnd)");
  }
  if (late_rule != LateDoubleSupportRule::kPaperEq16 && late_rule != LateDoubleSupportRule::kShortenByTwiceTheDelay) {
    throw InputError("SupportTimingParams.late_rule has an unknown value (expected kPaperEq16 or kShortenByTwiceTheDelay)");
  }
}

SupportTimingUpdate update_support_timing(const SupportTiming& timing, double now_s,
                                          std::optional<double> contact_s, const SupportTimingParams& params) {
  SupportTimingUpdate out;
  out.timing = timing;
  if (contact_s) {
    const double early_s = timing.landing_s - *contact_s;  // > 0: contact before the (extended) landing
    out.timing.single_support_s = timing.single_support_s - early_s;
    out.timing.landing_s = *contact_s;
    if (std::abs(early_s) <= kTimeTolerance_s) {
      out.change = TimingChange::kOnTimeContact;
    } else if (early_s > 0.0) {
      out.change = TimingChange::kEarlyContact;
    } else {
      out.change = TimingChange::kLateContact;
    }
    // Eq. (16) against the landing as planned, before any extension.
    const double plan_early_s = timing.planned_landing_s - *contact_s;
    if (plan_early_s > params.early_tolerance_s) {
      const double ds = params.rule == NextDoubleSupportRule::kPaperEq16
                            ? 2.0 * plan_early_s
                            : timing.next_double_support_s + 2.0 * plan_early_s;
      out.timing.next_double_support_s = std::max(ds, params.min_next_double_support_s);
    } else if (plan_early_s < -params.late_tolerance_s && params.late_rule == LateDoubleSupportRule::kShortenByTwiceTheDelay) {
      out.timing.next_double_support_s =
          std::max(timing.next_double_support_s + 2.0 * plan_early_s, params.min_late_double_support_s);
    }
    return out;
  }
  if (now_s >= timing.landing_s - kTimeTolerance_s) {
    out.timing.single_support_s += params.dt_s;
    out.timing.landing_s += params.dt_s;
    out.change = TimingChange::kExtended;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------

void RollingParams::validate() const { params::check(*this, "RollingParams"); }

AxisSample rolling_pitch(double t_s, const RollingTiming& timing, const RollingParams& params) {
  const AxisSample flat{0.0, 0.0, 0.0};
  const AxisSample toe{params.toe_off_pitch_rad, 0.0, 0.0};
  const AxisSample heel{params.heel_strike_pitch_rad, 0.0, 0.0};
  if (t_s <= timing.roll_start_s || t_s >= timing.roll_end_s) return flat;
  if (t_s < timing.lift_off_s) {
    return quintic_sample(flat, toe, timing.lift_off_s - timing.roll_start_s, t_s - timing.roll_start_s);
  }
  if (t_s < timing.touch_down_s) {
    return quintic_sample(toe, heel, timing.touch_down_s - timing.lift_off_s, t_s - timing.lift_off_s);
  }
  return quintic_sample(heel, flat, timing.roll_end_s - timing.touch_down_s, t_s - timing.touch_down_s);
}

Eigen::Matrix3d rolling_rotation(double pitch_rad) {
  return Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

Eigen::Vector3d pivot_vector(double t_s, double lift_off_s, double touch_down_s, const Eigen::Vector3d& toe_m,
                             const Eigen::Vector3d& heel_m) {
  if (t_s <= lift_off_s) return toe_m;
  if (t_s >= touch_down_s) return heel_m;
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    out[i] = MinVelocityTrajectory::solve(toe_m[i], 0.0, heel_m[i], 0.0, touch_down_s - lift_off_s)
                 .sample(t_s - lift_off_s)
                 .position_m;
  }
  return out;
}

AnklePose ankle_from_sole(const Eigen::Vector3d& sole_m, const Eigen::Vector3d& pivot_m,
                          const Eigen::Matrix3d& c_R_sole, const Eigen::Vector3d& admittance_m,
                          const Eigen::Matrix3d& w_R_c, const Eigen::Vector3d& sole_to_ankle_m) {
  AnklePose out;
  out.rotation = w_R_c * c_R_sole;
  out.position_m = sole_m + w_R_c * (pivot_m - c_R_sole * pivot_m) + admittance_m + out.rotation * sole_to_ankle_m;
  return out;
}

}  // namespace biped::controller
