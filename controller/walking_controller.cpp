#include "controller/walking_controller.h"

#include <algorithm>
#include <cmath>

#include "base/input_error.h"

namespace biped::controller {
namespace {

double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

Eigen::Matrix3d roll_pitch(double roll, double pitch) {
  return (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

void put2(std::array<double, 2>& a, const Eigen::Vector2d& v) { a = {v.x(), v.y()}; }

const ControllerParams& validated(const ControllerParams& params, const WalkPlanParams& walk) {
  params.validate();
  walk.validate();
  return params;
}

StateEstimatorParams estimator_params(const ControllerParams& p) {
  return {p.attitude, p.stabilizer.cog_velocity_filter_hz, p.pattern.gravity_m_s2, p.foot_model.vertical_stiffness_n_m,
          p.foot_model.rotational_stiffness_nm_rad};
}

PatternPlannerParams planner_params(const ControllerParams& p, const FootGeometry& g) {
  PatternPlannerParams pp;
  pp.pattern = p.pattern;
  pp.anchor = {g.ankle_in_sole_m, p.zmp_forward_offset_m, p.zmp_inward_offset_m};
  pp.lookahead_steps = p.lookahead_steps;
  pp.final_shift_s = p.final_shift_s;
  pp.measured_state_gain = p.measured_state_gain;
  pp.measured_state_band_m = p.measured_state_band_m;
  pp.measured_state_band_m_s = p.measured_state_band_m_s;
  return pp;
}

WaistForComOptions waist_options() {
  WaistForComOptions o;
  o.com_tolerance_m = 1e-7;
  o.max_iterations = 20;
  o.leg_ik.position_tolerance_m = 1e-10;
  o.leg_ik.rotation_tolerance_rad = 1e-10;
  o.leg_ik.max_iterations = 20;
  o.forward_state = false;  // the controller reads only the angles and the COM
  return o;
}

}  // namespace

namespace {

// The URDF's feet, with the mass below the ankle sensors a calibration fitted when one is given.
FootGeometry foot_geometry(const RobotModel& model, const ReactiveParams& reactive) {
  FootGeometry g = FootGeometry::of(model);
  if (reactive.sensor_foot_mass_kg > 0.0) g.foot_mass_kg = reactive.sensor_foot_mass_kg;
  return g;
}

}  // namespace

WalkingController::WalkingController(const RobotModel& model, const ControllerParams& params,
                                     const WalkPlanParams& walk)
    : model_(model),
      params_(validated(params, walk).with_additions_applied()),
      walk_(walk),
      kin_(model),
      kin_state_(kin_.make_state()),
      geometry_(foot_geometry(model, params_.reactive)),
      waist_options_(waist_options()),
      estimator_(estimator_params(params_), kin_, geometry_),
      pattern_(planner_params(params_, geometry_)),
      reactive_(params_.reactive, params_.release, params_.clearance, params_.swing, geometry_, params_.pattern.gravity_m_s2,
                params_.com_height_m),
      terrain_(params_.reactive, params_.landing, params_.off_plan, params_.ground_follow, params_.stabilizer, geometry_),
      stabilizer_(params_.stabilizer, geometry_, params_.pattern.gravity_m_s2),
      rolling_(params_.rolling, geometry_.sole_half_length_m) {}

FootMode WalkingController::foot_mode(int foot) const {
  if (schedule_.swing_foot() == foot) return reactive_.swing_mode();
  return terrain_.in_landing_phase(foot) ? FootMode::kLanding : FootMode::kStance;
}

EventSink WalkingController::event_sink(double t_s) { return EventSink{&out_.events, &out_.event_count, t_s}; }

const ControllerOutput& WalkingController::step(const SensorFrame& s) {
  out_.event_count = 0;
  out_.telemetry.replanned = 0;
  if (!initialised_) initialise(s);
  const double t = static_cast<double>(tick_) * kControlPeriod_s;
  const EventSink events = event_sink(t);

  advance_phase(t, events);
  const Estimate& est = estimator_.update(s, tick_, support_input());
  // Reactive swing control: admittance, detection, stop / release / replan, landing.
  const Reaction reaction = reactive_.react({t, &est, planned_soles_m_}, schedule_, events);
  pending_replan_ = pending_replan_ || reaction.replan;
  if (reaction.landed_foot >= 0) land(reaction.landed_foot, reaction.landing_m, t, events);
  // The phase may have been shortened by a landing: it still ends after this tick.
  if (pending_replan_) {
    pattern_.replan(schedule_, planned_soles_m_);
    out_.telemetry.replanned = 1;
    pending_replan_ = false;
  }
  support_ = support_polygon();
  if (pending_state_reset_) {
    pending_state_reset_ = false;
    pattern_.reset_to_measured(est.cog_m, est.cog_vel_m_s);
  }
  const PatternGeneratorOutput pg = pattern_.step(support_);
  stabilizer_.update({tick_, &pg, &support_, schedule_.swing_foot(), last_landed_foot_}, estimator_, terrain_,
                     planned_soles_m_);
  rolling_.update({t, &schedule_, reactive_.swing_mode() == FootMode::kTouchdown, last_landed_foot_,
                   {planned_soles_m_[kRight].x(), planned_soles_m_[kLeft].x()}});
  const std::array<Eigen::Isometry3d, 2> X_WS = sole_targets(t);
  const WaistForComResult ik = solve_whole_body(t, pg, X_WS);

  write_pattern_telemetry(t, pg);
  write_feet_telemetry(X_WS, ik);
  out_.command = q_command_;
  ++tick_;
  schedule_.count_tick();
  return out_;
}

void WalkingController::initialise(const SensorFrame& s) {
  const InitialPose pose = estimator_.initialise(s);
  planned_soles_m_ = pose.soles_m;
  waist_position_m_ = pose.waist_m;
  ik_com_m_ = pose.com_m;
  initial_com_z_m_ = pose.com_m.z();
  q_command_.q_des_rad = s.q_rad;
  pattern_.start(pose.com_m.head<2>());
  schedule_.build(walk_, params_.first_shift_s, params_.final_shift_s, planned_soles_m_, geometry_.ankle_in_sole_m);
  initialised_ = true;
  pending_replan_ = true;
}

void WalkingController::advance_phase(double t_s, const EventSink& events) {
  if (!schedule_.phase_over()) return;
  const bool extend = schedule_.current().type == WalkPhase::kSingleSupport &&
                      reactive_.swing_mode() != FootMode::kTouchdown && params_.reactive.update_timing &&
                      !params_.reactive.observe_only &&
                      schedule_.ticks_past_planned_landing() < to_ticks(params_.reactive.max_extension_s);
  if (extend) {
    schedule_.extend_by_one_tick();
    reactive_.extend_one_tick();
    pending_replan_ = true;
  } else {
    enter_next_phase(t_s, events);
  }
}

void WalkingController::enter_next_phase(double t_s, const EventSink& events) {
  const WalkPhaseSpec& prev = schedule_.current();
  if (prev.type == WalkPhase::kSingleSupport && reactive_.swing_mode() != FootMode::kTouchdown) {
    // The single support ended on time without a detected contact (update_timing off, or a
    // forced landing): the foot is where it was commanded, at the planned height.
    Eigen::Vector3d p = reactive_.command_m();
    p.z() = schedule_.landing_footprint().sole_m.z();
    land(prev.swing_foot, p, t_s, events);
  }
  schedule_.enter_next(tick_);
  const WalkPhaseSpec& ph = schedule_.current();
  if (ph.type == WalkPhase::kSingleSupport) {
    const int f = ph.swing_foot;
    const double stance_z = planned_soles_m_[static_cast<std::size_t>(1 - f)].z();
    reactive_.start_swing(f, planned_soles_m_[static_cast<std::size_t>(f)], schedule_.landing_footprint().sole_m, stance_z,
                          t_s, ph.ticks, events);
    rolling_.on_lift_off(f);
  }
  pending_replan_ = true;
}

void WalkingController::land(int foot, const Eigen::Vector3d& position_m, double t_s, const EventSink& events) {
  const Eigen::Vector3d planned = schedule_.landing_footprint().sole_m;
  planned_soles_m_[static_cast<std::size_t>(foot)] = position_m;
  rolling_.on_touch_down(foot, t_s);
  // A landing off the planned time or height found ground the plan did not expect.
  terrain_.on_landing(foot, terrain_.unexpected(position_m.z() - planned.z(), t_s - schedule_.planned_landing_s()), t_s);
  last_landed_foot_ = foot;
  // The following steps are replanned from where the foot really landed: the same step lengths
  // from there (measured from the footprint as planned at lift-off, before any contact moved it).
  // Their heights stay as planned: the controller knows nothing of the terrain, and each landing
  // finds its own height.
  const Eigen::Vector3d delta = reactive_.on_landing(foot, position_m);
  schedule_.landing_footprint().sole_m = position_m;
  if (params_.reactive.swing_replan) schedule_.shift_following_footprints(delta.head<2>());
  ++steps_completed_;
  pending_state_reset_ = params_.measured_state_at_landing;
  events.add(EventKind::kLanding, foot, 2, estimator_.estimate().fz_n[static_cast<std::size_t>(foot)], position_m, planned);
  pending_replan_ = true;
}

SupportInput WalkingController::support_input() const {
  return {schedule_.swing_foot(), planned_soles_m_, {rolling_.pivot_m(kRight), rolling_.pivot_m(kLeft)}};
}

ConvexPolygon WalkingController::support_polygon() const {
  const double margin = params_.support_margin_m;
  const int swing = schedule_.swing_foot();
  if (swing >= 0) return geometry_.sole_polygon(planned_soles_m_[static_cast<std::size_t>(1 - swing)], margin);
  return ConvexPolygon::hull_of(geometry_.sole_polygon(planned_soles_m_[kRight], margin),
                                geometry_.sole_polygon(planned_soles_m_[kLeft], margin));
}

std::array<Eigen::Isometry3d, 2> WalkingController::sole_targets(double t_s) {
  std::array<Eigen::Isometry3d, 2> X_WS;
  for (int f = 0; f < 2; ++f) {
    const std::size_t fi = static_cast<std::size_t>(f);
    Eigen::Vector3d p = planned_soles_m_[fi];
    if (schedule_.swing_foot() == f && reactive_.swing_mode() != FootMode::kTouchdown) {
      p = reactive_.advance(f, t_s);
    }
    p.z() += (f == kRight ? 0.5 : -0.5) * stabilizer_.force_difference_m();
    const RollPitch& d = stabilizer_.damping_rad(f);
    const Eigen::Matrix3d R_damp = roll_pitch(d[0], d[1]);
    const Eigen::Matrix3d R_roll = rolling_rotation(rolling_.pitch_rad(f));
    const Eigen::Vector3d& pv = rolling_.pivot_m(f);
    X_WS[fi] = Eigen::Isometry3d::Identity();
    X_WS[fi].translation() = p + R_damp * (pv - R_roll * pv);
    X_WS[fi].linear() = R_damp * R_roll;
  }
  return X_WS;
}

WaistForComResult WalkingController::solve_whole_body(double t_s, const PatternGeneratorOutput& pg,
                                                      const std::array<Eigen::Isometry3d, 2>& X_WS) {
  const int swing = schedule_.swing_foot();
  double ground_z = 0.5 * (planned_soles_m_[kRight].z() + planned_soles_m_[kLeft].z());
  if (swing >= 0) ground_z = planned_soles_m_[static_cast<std::size_t>(1 - swing)].z();
  // The ground under the robot moves when a foot lands higher or lower than planned: follow it
  // smoothly (first order), never in one tick, or the stiff servos would jerk the body.
  const double dt = kControlPeriod_s;
  ground_z_m_ += (ground_z - ground_z_m_) * dt / (dt + params_.ground_height_time_constant_s);
  const double settle = params_.com_settle_s > 0.0 ? smoothstep(t_s / params_.com_settle_s) : 1.0;
  const double com_z = ground_z_m_ + initial_com_z_m_ + settle * (params_.com_height_m - initial_com_z_m_);
  com_command_m_ = Eigen::Vector3d(pg.ref_cog_m.x(), pg.ref_cog_m.y(), com_z);
  const RollPitch& posture = stabilizer_.posture_rad();
  const Eigen::Matrix3d R_WB = roll_pitch(posture[0], posture[1]);
  const Eigen::Vector3d waist_guess = waist_position_m_ + (com_command_m_ - ik_com_m_);
  const WaistForComResult ik = kin_.solve_waist_for_com(com_command_m_, R_WB, X_WS[kRight], X_WS[kLeft], waist_guess,
                                                        q_command_.q_des_rad, kin_state_, waist_options_);
  waist_position_m_ = ik.waist_position_W;
  ik_com_m_ = ik.com_W;
  if (!ik.converged) ++ik_failures_;
  return ik;
}

void WalkingController::write_pattern_telemetry(double t_s, const PatternGeneratorOutput& pg) {
  Telemetry& tm = out_.telemetry;
  const WalkPhaseSpec& ph = schedule_.current();
  tm.tick = tick_;
  tm.time_s = t_s;
  tm.phase = static_cast<int>(ph.type);
  tm.swing_foot = schedule_.swing_foot();
  tm.step_index = steps_completed_;
  put2(tm.ideal_cog_m, pg.ideal.cog_m);
  put2(tm.ideal_zmp_m, pg.ideal.zmp_m);
  put2(tm.ref_cog_m, pg.ref_cog_m);
  put2(tm.ref_cog_vel_m_s, pg.ref_cog_vel_m_s);
  put2(tm.ref_zmp_unsaturated_m, pg.ref_zmp_unsaturated_m);
  put2(tm.ref_zmp_m, pg.ref_zmp_m);
  tm.zmp_saturated = pg.saturated ? 1 : 0;
  const int nv = static_cast<int>(std::min<std::size_t>(support_.size(), kTelemetryPolygonVertices));
  tm.support_vertex_count = nv;
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (int i = 0; i < kTelemetryPolygonVertices; ++i) {
    const Eigen::Vector2d v = nv > 0 ? support_.vertex(static_cast<std::size_t>(std::min(i, nv - 1))) : Eigen::Vector2d::Zero();
    tm.support_polygon_m[2 * i] = v.x();
    tm.support_polygon_m[2 * i + 1] = v.y();
  }
  for (std::size_t i = 0; i < support_.size(); ++i) {
    lo = lo.cwiseMin(support_.vertex(i));
    hi = hi.cwiseMax(support_.vertex(i));
  }
  put2(tm.support_min_m, lo);
  put2(tm.support_max_m, hi);
  const Estimate& est = estimator_.estimate();
  tm.measured_cog_m = {est.cog_m.x(), est.cog_m.y(), est.cog_m.z()};
  put2(tm.measured_cog_vel_m_s, est.cog_vel_m_s);
  put2(tm.measured_zmp_m, est.zmp_m);
  tm.measured_zmp_valid = est.zmp_valid ? 1 : 0;
  put2(tm.imu_roll_pitch_rad, Eigen::Vector2d(est.roll_pitch_rad[0], est.roll_pitch_rad[1]));
  const StabilizerOutput& so = stabilizer_.output();
  put2(tm.desired_zmp_m, so.desired_zmp_m);
  tm.force_difference_m = stabilizer_.force_difference_m();
  put2(tm.posture_correction_rad, Eigen::Vector2d(stabilizer_.posture_rad()[0], stabilizer_.posture_rad()[1]));
  const std::array<double, 2> durations = schedule_.coming_support_durations_s();
  tm.single_support_duration_s = durations[0];
  tm.next_double_support_s = durations[1];
}

void WalkingController::write_feet_telemetry(const std::array<Eigen::Isometry3d, 2>& X_WS, const WaistForComResult& ik) {
  Telemetry& tm = out_.telemetry;
  const Estimate& est = estimator_.estimate();
  const StabilizerOutput& so = stabilizer_.output();
  tm.foot_fz_n = {est.fz_n[0], est.fz_n[1]};
  for (int f = 0; f < 2; ++f) {
    const std::size_t fi = static_cast<std::size_t>(f);
    tm.force_ref_n[fi] = so.force_ref_n[fi];
    tm.cop_ref_m[2 * fi] = so.cop_ref_m[fi].x();
    tm.cop_ref_m[2 * fi + 1] = so.cop_ref_m[fi].y();
    tm.damping_rad[2 * fi] = stabilizer_.damping_rad(f)[0];
    tm.damping_rad[2 * fi + 1] = stabilizer_.damping_rad(f)[1];
    tm.foot_cop_m[2 * fi] = planned_soles_m_[fi].x() + est.cop_sole_m[fi].x();
    tm.foot_cop_m[2 * fi + 1] = planned_soles_m_[fi].y() + est.cop_sole_m[fi].y();
    const Eigen::Vector3d target = schedule_.swing_foot() == f ? reactive_.swing().target_m() : planned_soles_m_[fi];
    for (int i = 0; i < 3; ++i) {
      tm.sole_target_m[3 * fi + i] = planned_soles_m_[fi][i];
      tm.sole_command_m[3 * fi + i] = X_WS[fi].translation()[i];
      tm.landing_target_m[3 * fi + i] = target[i];
      tm.admittance_m[3 * fi + i] = reactive_.admittance_m(f)[i];
    }
    const ContactDetector& det = reactive_.detector(f);
    tm.contact_state[3 * fi] = det.horizontal_contact(0) ? 1.0 : 0.0;
    tm.contact_state[3 * fi + 1] = det.horizontal_contact(1) ? 1.0 : 0.0;
    tm.contact_state[3 * fi + 2] = det.vertical_contact() ? 1.0 : 0.0;
    tm.rolling_pitch_rad[fi] = rolling_.pitch_rad(f);
  }
  tm.waist_command_m = {waist_position_m_.x(), waist_position_m_.y(), waist_position_m_.z()};
  tm.com_command_m = {com_command_m_.x(), com_command_m_.y(), com_command_m_.z()};
  tm.ik_com_residual_m = ik.com_residual_m;
  tm.ik_sole_residual_m = std::max(ik.leg[0].position_residual_m, ik.leg[1].position_residual_m);
  tm.ik_converged = ik.converged ? 1 : 0;
  tm.ik_limit_joint = ik.leg[0].limit_hit ? ik.leg[0].limit_joint : (ik.leg[1].limit_hit ? ik.leg[1].limit_joint : -1);
  tm.ik_failures = ik_failures_;
}

}  // namespace biped::controller
