#include "controller/stabilizer.h"

#include <algorithm>

#include "robot/sensor_frame.h"

namespace biped::controller {

Stabilizer::Stabilizer(const StabilizerParams& params, const FootGeometry& geometry, double gravity_m_s2)
    : params_(params), geometry_(geometry), weight_n_(geometry.total_mass_kg * gravity_m_s2) {}

const StabilizerOutput& Stabilizer::update(const StabilizerInput& in, StateEstimator& estimator, TerrainAdaptation& terrain,
                                           std::array<Eigen::Vector3d, 2>& soles_m) {
  const Estimate& est = estimator.estimate();
  zmp_feedback(in, est);
  std::array<double, 2> share{};
  distribute(in, soles_m, share);
  for (int f = 0; f < 2; ++f) {
    foot_damping(f, share[static_cast<std::size_t>(f)], in, estimator, terrain, soles_m[static_cast<std::size_t>(f)]);
  }
  force_difference(in, est, terrain);
  posture(est);
  return out_;
}

void Stabilizer::zmp_feedback(const StabilizerInput& in, const Estimate& est) {
  // p_d = p_ref + k_x (x - x_ref) + k_v (x' - x'_ref), limited per axis, inside the support.
  const PatternGeneratorOutput& pg = *in.pattern;
  Eigen::Vector2d pd = pg.ref_zmp_m;
  if (params_.enabled && est.zmp_valid) {
    Eigen::Vector2d corr = params_.cog_position_gain * (est.cog_m.head<2>() - pg.ref_cog_m) +
                           params_.cog_velocity_gain_s * (est.cog_vel_m_s - pg.ref_cog_vel_m_s);
    for (int i = 0; i < 2; ++i) corr[i] = std::clamp(corr[i], -params_.max_zmp_correction_m, params_.max_zmp_correction_m);
    pd = in.support->clamp(pd + corr);
  }
  out_.desired_zmp_m = pd;
}

void Stabilizer::distribute(const StabilizerInput& in, const std::array<Eigen::Vector3d, 2>& soles_m, std::array<double, 2>& share) {
  const Eigen::Vector2d& pd = out_.desired_zmp_m;
  for (int f = 0; f < 2; ++f) {
    out_.cop_ref_m[static_cast<std::size_t>(f)] = geometry_.sole_polygon(soles_m[static_cast<std::size_t>(f)], 0.0).clamp(pd);
  }
  if (in.swing_foot >= 0) {
    share[static_cast<std::size_t>(in.swing_foot)] = 0.0;
    share[static_cast<std::size_t>(1 - in.swing_foot)] = 1.0;
  } else {
    // The weight shares by where the desired ZMP lies between the feet.
    const Eigen::Vector2d cr = soles_m[kRight].head<2>(), cl = soles_m[kLeft].head<2>();
    const Eigen::Vector2d d = cr - cl;
    const double s = d.squaredNorm() > 1e-9 ? std::clamp((pd - cl).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.5;
    share = {s, 1.0 - s};
  }
  for (int f = 0; f < 2; ++f) out_.force_ref_n[static_cast<std::size_t>(f)] = share[static_cast<std::size_t>(f)] * weight_n_;
}

void Stabilizer::foot_damping(int f, double share, const StabilizerInput& in, StateEstimator& estimator,
                              TerrainAdaptation& terrain, Eigen::Vector3d& sole_m) {
  // Eq. (18) on the centre of pressure: delta' = (tau_ref - tau) / D - (delta - hold) / T. In the
  // landing phase the terrain adaptation's edge damping replaces it.
  const std::size_t fi = static_cast<std::size_t>(f);
  const Estimate& est = estimator.estimate();
  RollPitch& d = feet_[fi].damping;
  RollPitch& hold = feet_[fi].hold;
  const double fz = est.fz_n[fi];
  const double t = static_cast<double>(in.tick) * kControlPeriod_s;
  const bool swinging = in.swing_foot == f;
  const bool landing = terrain.in_landing_phase(f);
  terrain.check_tilt(f, t, fz, weight_n_, swinging, estimator);
  terrain.settle(f, out_.force_ref_n[fi], swinging, fz, in.last_landed_foot, sole_m.z());
  const bool touching =
      params_.enabled && (landing || !swinging) && fz > (landing ? terrain.landing_touch_force_n() : params_.damping_min_force_n);
  const RollPitch d_before = d;
  const double dt = kControlPeriod_s;
  if (landing) {
    if (touching) terrain.edge_damping(f, fz, est.cop_sole_m[fi], out_.desired_zmp_m, out_.cop_ref_m[fi], sole_m, d);
    terrain.count_landing_tick(f, d, hold);
  } else if (touching && share > 0.0) {
    const Eigen::Vector2d err = out_.cop_ref_m[fi] - sole_m.head<2>() - est.cop_sole_m[fi];
    const double D = terrain.damping_gain_nms_rad(f);
    d[1] += dt * (err.x() * fz / D - (d[1] - hold[1]) / params_.damping_time_constant_s);   // pitch
    d[0] += dt * (-err.y() * fz / D - (d[0] - hold[0]) / params_.damping_time_constant_s);  // roll
    terrain.follow_ground(f, in.tick, fz, weight_n_, est.cop_sole_m[fi], estimator, d, hold);
  } else if (swinging) {
    // In the air: back to a flat sole for the next landing.
    hold = {0.0, 0.0};
    d[0] -= dt * d[0] / kSwingRelaxTime_s;
    d[1] -= dt * d[1] / kSwingRelaxTime_s;
  }
  d[0] = std::clamp(d[0], -params_.damping_limit_rad, params_.damping_limit_rad);
  d[1] = std::clamp(d[1], -params_.damping_limit_rad, params_.damping_limit_rad);
  if (touching && landing) terrain.turn_about_rest_point(f, est.cop_sole_m[fi], d_before, d, sole_m);
}

void Stabilizer::force_difference(const StabilizerInput& in, const Estimate& est, const TerrainAdaptation& terrain) {
  // dz' = (df_ref - df) / D_z - dz / T_z with both feet loaded; otherwise it relaxes.
  const double T = params_.force_difference_time_constant_s;
  const double dt = kControlPeriod_s;
  if (params_.enabled && in.swing_foot < 0 && est.zmp_valid) {
    const double dref = out_.force_ref_n[kLeft] - out_.force_ref_n[kRight];
    const double dmeas = est.fz_n[kLeft] - est.fz_n[kRight];
    force_difference_m_ += dt * ((dref - dmeas) / terrain.force_difference_damping_ns_m() - force_difference_m_ / T);
  } else {
    force_difference_m_ -= dt * force_difference_m_ / T;
  }
  force_difference_m_ = std::clamp(force_difference_m_, -params_.force_difference_limit_m, params_.force_difference_limit_m);
}

void Stabilizer::posture(const Estimate& est) {
  for (int i = 0; i < 2; ++i) {
    double& c = posture_rad_[static_cast<std::size_t>(i)];
    const double g = params_.enabled ? params_.posture_gain_1_s : 0.0;
    c += kControlPeriod_s * (-g * est.roll_pitch_rad[static_cast<std::size_t>(i)] - c / params_.posture_time_constant_s);
    c = std::clamp(c, -params_.posture_limit_rad, params_.posture_limit_rad);
  }
}

}  // namespace biped::controller
