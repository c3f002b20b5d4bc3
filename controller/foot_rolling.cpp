#include "controller/foot_rolling.h"

#include <utility>

#include "robot/sensor_frame.h"

namespace biped::controller {
namespace {
// Toe-off only for a foot this far behind the other one (not from side-by-side feet).
constexpr double kRollingMinStepBehind_m = 0.05;
}  // namespace

FootRolling::FootRolling(const RollingParams& params, double sole_half_length_m)
    : params_(params), toe_m_(sole_half_length_m, 0.0, 0.0), heel_m_(-sole_half_length_m, 0.0, 0.0) {}

void FootRolling::on_lift_off(int foot) {
  Foot& f = feet_[static_cast<std::size_t>(foot)];
  f.lift_pitch_rad = f.pitch_rad;
}

void FootRolling::on_touch_down(int foot, double t_s) {
  Foot& f = feet_[static_cast<std::size_t>(foot)];
  f.touch_pitch_rad = f.pitch_rad;
  f.touch_time_s = t_s;
}

std::pair<double, Eigen::Vector3d> FootRolling::sample(int foot, const RollingInput& in) const {
  const Foot& ft = feet_[static_cast<std::size_t>(foot)];
  const WalkSchedule& sc = *in.schedule;
  const WalkPhaseSpec& ph = sc.current();
  const double t = in.t_s;
  const double t0 = sc.phase_start_s();
  if (ph.type == WalkPhase::kSingleSupport && ph.swing_foot == foot) {
    if (in.touched_down) return {ft.pitch_rad, heel_m_};
    const double t_land = sc.planned_landing_s();
    const double pitch =
        quintic_sample({ft.lift_pitch_rad, 0.0, 0.0}, {params_.heel_strike_pitch_rad, 0.0, 0.0}, t_land - t0, t - t0).position_m;
    return {pitch, pivot_vector(t, t0, t_land, toe_m_, heel_m_)};
  }
  if (ph.type == WalkPhase::kSingleSupport) return {0.0, Eigen::Vector3d::Zero()};
  const double mid = t0 + 0.5 * ph.ticks * kControlPeriod_s;
  const WalkPhaseSpec* next = sc.next();
  const bool next_swing = next != nullptr && next->type == WalkPhase::kSingleSupport && next->swing_foot == foot;
  if (in.last_landed_foot == foot && t < mid && ft.touch_pitch_rad != 0.0) {
    // Just landed: flat about the heel by the middle of this double support.
    const double pitch =
        quintic_sample({ft.touch_pitch_rad, 0.0, 0.0}, {0.0, 0.0, 0.0}, mid - ft.touch_time_s, t - ft.touch_time_s).position_m;
    return {pitch, heel_m_};
  }
  const std::size_t fi = static_cast<std::size_t>(foot);
  if (next_swing && params_.toe_off_pitch_rad > 0.0 && in.sole_x_m[fi] < in.sole_x_m[1 - fi] - kRollingMinStepBehind_m) {
    // The rear foot before its lift-off: up on its toe.
    const double lift = t0 + ph.ticks * kControlPeriod_s;
    const double pitch = quintic_sample({0.0, 0.0, 0.0}, {params_.toe_off_pitch_rad, 0.0, 0.0}, lift - mid, t - mid).position_m;
    return {pitch, toe_m_};
  }
  return {0.0, Eigen::Vector3d::Zero()};
}

void FootRolling::update(const RollingInput& in) {
  const bool rolling = params_.toe_off_pitch_rad != 0.0 || params_.heel_strike_pitch_rad != 0.0;
  for (int f = 0; f < 2; ++f) {
    const auto [pitch, pivot] = sample(f, in);
    Foot& ft = feet_[static_cast<std::size_t>(f)];
    ft.pitch_rad = pitch;
    // Without rolling the sole centre is the reference point, as it is for a flat foot.
    ft.pivot_m = rolling ? pivot : Eigen::Vector3d::Zero();
  }
}

}  // namespace biped::controller
