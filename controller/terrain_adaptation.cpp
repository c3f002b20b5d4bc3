#include "controller/terrain_adaptation.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "controller/walk_schedule.h"
#include "robot/sensor_frame.h"

namespace biped::controller {
namespace {
// A desired ZMP within this of a sole is "on" it (landing_edge_reference_at_sole_only).
constexpr double kZmpOnSole_m = 0.005;
// A measured centre of pressure within this fraction of the sole's half length and half width
// is on the sole (1 % beyond its outline for the force sensor's error at the rim).
constexpr double kCopOnSoleFraction = 1.01;

// The part of d beyond a dead band of +-band (0 inside it).
double beyond(double d, double band) { return d > band ? d - band : (d < -band ? d + band : 0.0); }

// A gain that differs for a foot that landed off the plan: its own value there, unless it has
// none (the parameters' `inherit`), otherwise the stabilizer's.
double off_plan_or(bool off_plan, const std::optional<double>& off_plan_value, double stabilizer_value) {
  return off_plan && off_plan_value ? *off_plan_value : stabilizer_value;
}

Eigen::Matrix3d roll_pitch_rotation(double roll, double pitch) {
  return (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}
}  // namespace

TerrainAdaptation::TerrainAdaptation(const ReactiveParams& reactive, const LandingParams& landing,
                                     const OffPlanParams& off_plan, const GroundFollowParams& ground_follow,
                                     const StabilizerParams& stabilizer, const FootGeometry& geometry)
    : rp_(reactive), landing_(landing), off_plan_(off_plan), gf_(ground_follow), sp_(stabilizer), geometry_(geometry) {}

bool TerrainAdaptation::unexpected(double height_error_m, double time_error_s) const {
  return std::abs(height_error_m) > rp_.landing_height_tolerance_m || std::abs(time_error_s) > rp_.landing_time_tolerance_s;
}

bool TerrainAdaptation::on_landing(int foot, bool unexpected, double t_s) {
  Foot& ft = feet_[static_cast<std::size_t>(foot)];
  ft.off_plan = rp_.phase_gains && unexpected;
  ft.tilted = false;
  ft.touch_time_s = t_s;
  if (ft.off_plan) {
    ft.landing_ticks_left = landing_.enabled ? to_ticks(landing_.compliance_s) : 0;
    ft.rest_valid = false;
  }
  return ft.off_plan;
}

void TerrainAdaptation::check_tilt(int foot, double t_s, double fz_n, double weight_n, bool swinging,
                                   StateEstimator& estimator) {
  Foot& ft = feet_[static_cast<std::size_t>(foot)];
  const double since_touch_s = t_s - ft.touch_time_s;
  if (!rp_.phase_gains || !off_plan_.enabled || off_plan_.tilt_rad <= 0.0 || ft.off_plan || swinging ||
      since_touch_s >= off_plan_.tilt_window_s || fz_n <= gf_.min_load * weight_n) {
    return;
  }
  const Eigen::Vector2d& tilt = estimator.sole_roll_pitch(foot);
  if (std::abs(tilt.x()) > off_plan_.tilt_rad || std::abs(tilt.y()) > off_plan_.tilt_rad) {
    ft.off_plan = true;
    ft.tilted = true;
  }
}

void TerrainAdaptation::settle(int foot, double force_ref_n, bool swinging, double fz_n, int last_landed_foot,
                               double& sole_z_m) {
  Foot& ft = feet_[static_cast<std::size_t>(foot)];
  const bool landing = ft.landing_ticks_left > 0;
  // Only the foot that landed last may reach down for the ground (the other one, now trailing,
  // unloads as it should before its lift-off).
  const bool expected = force_ref_n > landing_.settle_force_n || (landing_.settle_in_landing_phase && landing);
  const bool unsupported = rp_.phase_gains && landing_.enabled && last_landed_foot == foot && !swinging && expected && fz_n < rp_.vertical_release_n;
  ft.unsupported_ticks = unsupported ? ft.unsupported_ticks + 1 : 0;
  if (ft.unsupported_ticks > to_ticks(landing_.settle_delay_s)) sole_z_m -= kControlPeriod_s * landing_.settle_speed_m_s;
}

void TerrainAdaptation::edge_damping(int foot, double fz_n, const Eigen::Vector2d& cop_sole_m,
                                     const Eigen::Vector2d& desired_zmp_m, const Eigen::Vector2d& cop_ref_m,
                                     const Eigen::Vector3d& sole_m, RollPitch& damping) const {
  (void)foot;
  const Eigen::Vector2d& c = cop_sole_m;
  const double ex = landing_.flat_fraction * geometry_.sole_half_length_m;
  const double ey = landing_.flat_fraction * geometry_.sole_half_width_m;
  // A centre of pressure on the rim where the stabilizer wants it (its reference is on the rim
  // too: the ZMP is saturated there) is no sign of a tilted sole.
  const bool ref_on_sole =
      !landing_.edge_reference_at_sole_only || geometry_.sole_polygon(sole_m, 0.0).distance(desired_zmp_m) < kZmpOnSole_m;
  const Eigen::Vector2d r = ref_on_sole ? Eigen::Vector2d(cop_ref_m - sole_m.head<2>()) : Eigen::Vector2d::Zero();
  const Eigen::Vector2d err(std::clamp(c.x(), std::min(-ex, r.x()), std::max(ex, r.x())) - c.x(),
                            std::clamp(c.y(), std::min(-ey, r.y()), std::max(ey, r.y())) - c.y());
  const double lim = landing_.edge_rate_limit_rad_s;
  const double dt = kControlPeriod_s;
  damping[1] += dt * std::clamp(err.x() * fz_n / landing_.edge_damping_nms_rad, -lim, lim);   // pitch
  damping[0] += dt * std::clamp(-err.y() * fz_n / landing_.edge_damping_nms_rad, -lim, lim);  // roll
}

void TerrainAdaptation::count_landing_tick(int foot, const RollPitch& damping, RollPitch& hold) {
  Foot& ft = feet_[static_cast<std::size_t>(foot)];
  if (--ft.landing_ticks_left == 0 && landing_.hold_angle) hold = damping;
}

void TerrainAdaptation::turn_about_rest_point(int foot, const Eigen::Vector2d& cop_sole_m, const RollPitch& damping_before,
                                              const RollPitch& damping, Eigen::Vector3d& sole_m) {
  if (!landing_.edge_pivot) return;
  Foot& ft = feet_[static_cast<std::size_t>(foot)];
  // The turn since the first rest, not the sum of each tick's: a sole that rocks between two
  // rims does not sink.
  if (!ft.rest_valid) {
    ft.rest_valid = true;
    ft.rest_point_m = Eigen::Vector3d(cop_sole_m.x(), cop_sole_m.y(), 0.0);
    ft.rest_start_rad = damping_before;
    ft.rest_shift_m.setZero();
  }
  const Eigen::Vector3d shift = (roll_pitch_rotation(ft.rest_start_rad[0], ft.rest_start_rad[1]) -
                                 roll_pitch_rotation(damping[0], damping[1])) *
                                ft.rest_point_m;
  sole_m += shift - ft.rest_shift_m;
  ft.rest_shift_m = shift;
}

double TerrainAdaptation::damping_gain_nms_rad(int foot) const {
  const Foot& ft = feet_[static_cast<std::size_t>(foot)];
  return off_plan_or(off_plan_.enabled && ft.tilted, off_plan_.tilted_damping_nms_rad,
                     off_plan_or(off_plan_gains(ft), off_plan_.damping_nms_rad, sp_.damping_nms_rad));
}

double TerrainAdaptation::force_difference_damping_ns_m() const {
  return off_plan_or(off_plan_gains(feet_[0]) || off_plan_gains(feet_[1]), off_plan_.force_difference_damping_ns_m,
                     sp_.force_difference_damping_ns_m);
}

void TerrainAdaptation::follow_ground(int foot, std::uint64_t tick, double fz_n, double weight_n,
                                      const Eigen::Vector2d& cop_sole_m, StateEstimator& estimator, RollPitch& damping,
                                      RollPitch& hold) {
  Foot& ft = feet_[static_cast<std::size_t>(foot)];
  const Eigen::Vector2d& c = cop_sole_m;
  // Out to a wider centre of pressure on a foot that landed off the plan: its sole may lie flat
  // on ground that falls away, with the body leaning over it.
  const double frac = off_plan_or(off_plan_gains(ft), off_plan_.ground_follow_cop_fraction, gf_.cop_fraction);
  auto cop_within = [&](double fraction) {
    return std::abs(c.x()) < fraction * geometry_.sole_half_length_m && std::abs(c.y()) < fraction * geometry_.sole_half_width_m;
  };
  const bool loaded = gf_.enabled && gf_.gain_1_s > 0.0 && fz_n > gf_.min_load * weight_n;
  const bool follow = loaded && cop_within(frac);
  // Further out a sole that landed off the plan may pivot on its rim (or on a ridge or a corner
  // of the ground under it): the lead alone then turns the ankle with it. A centre of pressure
  // measured beyond the sole's outline is no sole resting on anything.
  const bool lead_only = !follow && loaded && cop_within(kCopOnSoleFraction) && off_plan_.lead_at_rim && off_plan_gains(ft);
  if (!follow && !lead_only) return;
  const Eigen::Vector2d ground = estimator.sole_roll_pitch(foot);
  const bool have_turn = ft.follow_tick + 1 == static_cast<std::int64_t>(tick);
  const Eigen::Vector2d turn = have_turn ? Eigen::Vector2d(ground - ft.follow_ground_rad) : Eigen::Vector2d::Zero();
  ft.follow_ground_rad = ground;
  ft.follow_tick = static_cast<std::int64_t>(tick);
  const double band = gf_.dead_band_rad;
  for (int k = 0; k < 2; ++k) {
    const std::size_t ki = static_cast<std::size_t>(k);
    // The lead only while the sole turns away from the held angle (it tips), not while it comes
    // back toward it: on a sustained slope a lead on the way back overshoots.
    if (std::abs(ground[k] - hold[ki]) >= band && turn[k] * (ground[k] - hold[ki]) > 0.0) {
      damping[ki] += gf_.lead * turn[k];
      hold[ki] += gf_.lead * turn[k];
    }
    const double step = lead_only ? 0.0 : kControlPeriod_s * gf_.gain_1_s * beyond(ground[k] - hold[ki], band);
    damping[ki] += step;
    hold[ki] += step;
  }
}

}  // namespace biped::controller
