#include "app/params.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "base/input_error.h"

namespace biped::app {
namespace {
constexpr double kBig = std::numeric_limits<double>::max();
}

sim::SimParams bind_sim_params(const ParamSet& p) {
  sim::SimParams s;
  s.physics_step_s = p.get_double("sim.physics_step_s", 1e-4, 0.005);
  s.stepper = p.get_enum("sim.stepper", {"world_step", "quick_step"});
  s.quick_step_iterations = p.get_int("sim.quick_step_iterations", 1, 1000);
  s.gravity_m_s2 = p.get_double("sim.gravity_m_s2", 0.0, 100.0);
  s.spawn_clearance_m = p.get_double("sim.spawn_clearance_m", 0.0, 0.1);
  s.sensor_noise = p.get_bool("sim.sensor_noise");
  s.contact.friction_mu = p.get_double("sim.contact.friction_mu", 0.0, 10.0);
  s.contact.stiffness_n_m = p.get_double("sim.contact.stiffness_n_m", 1.0, 1e9);
  s.contact.damping_ns_m = p.get_double("sim.contact.damping_ns_m", 0.0, 1e7);
  s.contact.surface_layer_m = p.get_double("sim.contact.surface_layer_m", 0.0, 0.01);
  s.contact.max_correcting_vel_m_s = p.get_double("sim.contact.max_correcting_vel_m_s", 1e-6, 100.0);
  s.contact.max_contacts_per_pair = p.get_int("sim.contact.max_contacts_per_pair", 1, 64);
  s.servo.position_gain_1_s = p.get_double("sim.servo.position_gain_1_s", 1e-3, 2000.0);
  s.servo.effort_scale = p.get_double("sim.servo.effort_scale", 1e-3, 10.0);
  s.noise.encoder_rad = p.get_double("sim.noise.encoder_rad", 0.0, 1.0);
  s.noise.encoder_velocity_rad_s = p.get_double("sim.noise.encoder_velocity_rad_s", 0.0, 10.0);
  s.noise.force_n = p.get_double("sim.noise.force_n", 0.0, 1000.0);
  s.noise.torque_nm = p.get_double("sim.noise.torque_nm", 0.0, 100.0);
  s.noise.gyro_rad_s = p.get_double("sim.noise.gyro_rad_s", 0.0, 10.0);
  s.noise.accel_m_s2 = p.get_double("sim.noise.accel_m_s2", 0.0, 100.0);
  s.validate();
  return s;
}

controller::ControllerParams bind_controller_params(const ParamSet& p) {
  controller::ControllerParams c;
  c.com_height_m = p.get_double("controller.com_height_m", 0.5, 0.9);
  c.pattern.com_height_m = c.com_height_m;
  c.com_settle_s = p.get_double("controller.com_settle_s", 0.0, 10.0);
  c.ground_height_time_constant_s = p.get_double("controller.ground_height_time_constant_s", 0.0, 10.0);
  c.first_shift_s = p.get_double("controller.first_shift_s", 0.05, 5.0);
  c.final_shift_s = p.get_double("controller.final_shift_s", 0.05, 5.0);
  c.lookahead_steps = p.get_int("controller.lookahead_steps", 1, 12);
  c.measured_state_at_landing = p.get_bool("controller.measured_state_at_landing");
  c.ik_clamp_to_limits = p.get_bool("controller.ik_clamp_to_limits");
  c.measured_state_gain = p.get_double("controller.measured_state_gain", 0.0, 1.0);
  c.measured_state_band_m = p.get_double("controller.measured_state_band_m", 0.0, 1.0);
  c.measured_state_band_m_s = p.get_double("controller.measured_state_band_m_s", 0.0, 10.0);
  c.zmp_forward_offset_m = p.get_double("controller.zmp_forward_offset_m", -0.1, 0.1);
  c.zmp_inward_offset_m = p.get_double("controller.zmp_inward_offset_m", -0.05, 0.05);
  c.support_margin_m = p.get_double("controller.support_margin_m", 0.0, 0.05);
  c.pattern.feedback_fast_pole_per_s = p.get_double("controller.pattern.feedback_fast_pole_per_s", 0.1, 1000.0);
  c.swing.swing_height_m = p.get_double("controller.swing.swing_height_m", 0.0, 0.3);
  c.swing.descent_speed_m_s = p.get_double("controller.swing.descent_speed_m_s", 0.0, 2.0);
  c.swing.constant_descent_s = p.get_double("controller.swing.constant_descent_s", 0.0, 1.0);
  c.swing.lift_fraction = p.get_double("controller.swing.lift_fraction", 0.01, 0.99);
  c.swing.horizontal_end_before_landing_s = p.get_double("controller.swing.horizontal_end_before_landing_s", 0.0, 1.0);
  c.swing.stop_time_s = p.get_double("controller.swing.stop_time_s", 0.0, 1.0);
  c.swing.release_speed_limit_m_s = p.get_double("controller.swing.release_speed_limit_m_s", 0.0, 5.0);
  c.swing.late_descent_limit_m = p.get_double("controller.swing.late_descent_limit_m", 0.0, 0.3);
  c.rolling.toe_off_pitch_rad = p.get_double("controller.rolling.toe_off_pitch_rad", 0.0, 0.8);
  c.rolling.heel_strike_pitch_rad = p.get_double("controller.rolling.heel_strike_pitch_rad", -0.8, 0.0);
  c.attitude.ideal = p.get_bool("controller.attitude.ideal");
  c.attitude.accel_correction_gain_1_s = p.get_double("controller.attitude.accel_correction_gain_1_s", 0.0, 100.0);
  c.attitude.accel_gate_m_s2 = p.get_double("controller.attitude.accel_gate_m_s2", 1e-6, 100.0);
  controller::StabilizerParams& st = c.stabilizer;
  const std::string s = "controller.stabilizer.";
  st.enabled = p.get_bool(s + "enabled");
  st.cog_position_gain = p.get_double(s + "cog_position_gain", 0.0, 20.0);
  st.cog_velocity_gain_s = p.get_double(s + "cog_velocity_gain_s", 0.0, 5.0);
  st.cog_velocity_filter_hz = p.get_double(s + "cog_velocity_filter_hz", 0.1, 100.0);
  st.max_zmp_correction_m = p.get_double(s + "max_zmp_correction_m", 0.0, 0.3);
  st.damping_nms_rad = p.get_double(s + "damping_nms_rad", 1.0, 1e5);
  st.damping_time_constant_s = p.get_double(s + "damping_time_constant_s", 0.01, 100.0);
  st.damping_limit_rad = p.get_double(s + "damping_limit_rad", 0.0, 0.5);
  st.damping_min_force_n = p.get_double(s + "damping_min_force_n", 0.0, 1000.0);
  st.force_difference_damping_ns_m = p.get_double(s + "force_difference_damping_ns_m", 10.0, 1e7);
  st.force_difference_time_constant_s = p.get_double(s + "force_difference_time_constant_s", 0.01, 100.0);
  st.force_difference_limit_m = p.get_double(s + "force_difference_limit_m", 0.0, 0.1);
  st.posture_gain_1_s = p.get_double(s + "posture_gain_1_s", 0.0, 50.0);
  st.posture_time_constant_s = p.get_double(s + "posture_time_constant_s", 0.01, 100.0);
  st.posture_limit_rad = p.get_double(s + "posture_limit_rad", 0.0, 0.5);
  st.ground_follow_gain_1_s = p.get_double(s + "ground_follow_gain_1_s", 0.0, 200.0);
  st.ground_follow_dead_band_rad = p.get_double(s + "ground_follow_dead_band_rad", 0.0, 0.1);
  st.ground_follow_lead = p.get_double(s + "ground_follow_lead", 0.0, 5.0);
  st.ground_follow_min_load = p.get_double(s + "ground_follow_min_load", 0.0, 1.0);
  st.ground_follow_cop_fraction = p.get_double(s + "ground_follow_cop_fraction", 0.0, 1.0);
  controller::ReactiveParams& r = c.reactive;
  const std::string q = "controller.reactive.";
  r.phase_gains = p.get_bool(q + "phase_gains");
  r.swing_replan = p.get_bool(q + "swing_replan");
  r.update_timing = p.get_bool(q + "update_timing");
  r.swing_mass_kg = p.get_double(q + "swing_mass_kg", 0.01, 100.0);
  r.swing_damping_ns_m = p.get_double(q + "swing_damping_ns_m", 0.0, 1e5);
  r.swing_stiffness_n_m = p.get_double(q + "swing_stiffness_n_m", 0.0, 1e6);
  r.swing_force_gain = p.get_double(q + "swing_force_gain", 0.0, 10.0);
  r.landing_vertical_force_gain = p.get_double(q + "landing_vertical_force_gain", 0.0, 10.0);
  r.max_displacement_m = p.get_double(q + "max_displacement_m", 0.001, 0.2);
  r.horizontal_detect_m = p.get_double(q + "horizontal_detect_m", 1e-4, 0.2);
  r.horizontal_release_m = p.get_double(q + "horizontal_release_m", 0.0, 0.2);
  r.release_min_time_to_landing_s = p.get_double(q + "release_min_time_to_landing_s", 0.0, 5.0);
  r.retreat_at_release_deadline = p.get_bool(q + "retreat_at_release_deadline");
  r.landing_height_from_feet = p.get_bool(q + "landing_height_from_feet");
  r.replan_on_contact = p.get_bool(q + "replan_on_contact");
  r.release_delay_max_s = p.get_double(q + "release_delay_max_s", 0.0, 1.0);
  r.release_capture_gain = p.get_double(q + "release_capture_gain", 0.0, 2.0);
  r.release_capture_max_m = p.get_double(q + "release_capture_max_m", 0.0, 0.2);
  r.retreat_m = p.get_double(q + "retreat_m", 0.0, 0.2);
  r.obstacle_clearance_m = p.get_double(q + "obstacle_clearance_m", 0.0, 0.2);
  r.replan_min_step_m = p.get_double(q + "replan_min_step_m", -0.5, 0.5);
  r.horizontal_release_ticks = p.get_int(q + "horizontal_release_ticks", 1, 200);
  r.vertical_detect_n = p.get_double(q + "vertical_detect_n", 1.0, 2000.0);
  r.vertical_release_n = p.get_double(q + "vertical_release_n", 0.0, 2000.0);
  r.min_hold_ticks = p.get_int(q + "min_hold_ticks", 0, 200);
  r.min_next_double_support_s = p.get_double(q + "min_next_double_support_s", 0.0, 2.0);
  r.min_late_double_support_s = p.get_double(q + "min_late_double_support_s", 0.0, 2.0);
  r.max_extension_s = p.get_double(q + "max_extension_s", 0.0, 2.0);
  r.landing_hold_angle = p.get_bool(q + "landing_hold_angle");
  r.landing_edge_pivot = p.get_bool(q + "landing_edge_pivot");
  r.landing_edge_reference_at_sole_only = p.get_bool(q + "landing_edge_reference_at_sole_only");
  r.landing_settle_in_landing_phase = p.get_bool(q + "landing_settle_in_landing_phase");
  r.landing_compliance_s = p.get_double(q + "landing_compliance_s", 0.0, 2.0);
  r.landing_flat_fraction = p.get_double(q + "landing_flat_fraction", 0.0, 1.0);
  r.landing_edge_damping_nms_rad = p.get_double(q + "landing_edge_damping_nms_rad", 0.1, 1e5);
  r.landing_edge_rate_limit_rad_s = p.get_double(q + "landing_edge_rate_limit_rad_s", 0.0, 20.0);
  r.landing_height_tolerance_m = p.get_double(q + "landing_height_tolerance_m", 0.0, 0.5);
  r.landing_time_tolerance_s = p.get_double(q + "landing_time_tolerance_s", 0.0, 1.0);
  r.landing_settle_speed_m_s = p.get_double(q + "landing_settle_speed_m_s", 0.0, 1.0);
  r.landing_settle_force_n = p.get_double(q + "landing_settle_force_n", 0.0, 2000.0);
  r.landing_settle_delay_s = p.get_double(q + "landing_settle_delay_s", 0.0, 2.0);
  r.off_plan_damping_nms_rad = p.get_double(q + "off_plan_damping_nms_rad", 0.0, 1e5);
  r.off_plan_force_difference_damping_ns_m = p.get_double(q + "off_plan_force_difference_damping_ns_m", 0.0, 1e7);
  r.off_plan_ground_follow_cop_fraction = p.get_double(q + "off_plan_ground_follow_cop_fraction", 0.0, 1.0);
  r.off_plan_lead_at_rim = p.get_bool(q + "off_plan_lead_at_rim");
  r.rise_to_stance_height = p.get_bool(q + "rise_to_stance_height");
  r.rise_to_stance_margin_m = p.get_double(q + "rise_to_stance_margin_m", 0.0, 0.1);
  r.rise_wait_max_extension = p.get_double(q + "rise_wait_max_extension", 0.5, 1.0);
  r.off_plan_tilt_rad = p.get_double(q + "off_plan_tilt_rad", 0.0, 0.5);
  r.off_plan_tilt_window_s = p.get_double(q + "off_plan_tilt_window_s", 0.0, 2.0);
  r.tilted_damping_nms_rad = p.get_double(q + "tilted_damping_nms_rad", 0.0, 1e5);
  (void)kBig;
  c.validate();
  return c;
}

controller::WalkPlanParams walk_plan(const Scenario& s) {
  controller::WalkPlanParams w;
  if (!s.walk) return w;
  w.enabled = true;
  w.start_s = s.walk->start_s;
  w.steps = s.walk->steps;
  w.step_lengths_m = s.walk->step_lengths_m;
  w.step_width_m = s.walk->step_width_m;
  w.single_support_s = s.walk->single_support_s;
  w.double_support_s = s.walk->double_support_s;
  w.first_swing_foot = s.walk->first_swing_foot;
  w.validate();
  return w;
}

sim::SimSetup sim_setup(const Scenario& s, const sim::SimParams& params) {
  sim::SimSetup setup;
  setup.params = params;
  setup.upper_body = s.robot.upper_body == UpperBody::kFull ? sim::UpperBody::kFull : sim::UpperBody::kLocked;
  setup.seed = s.seed;
  setup.initial_q_rad = half_sitting_posture();
  setup.terrain = s.terrain.tiles;
  return setup;
}

ParamSet load_params_for(const Scenario& s) {
  ParamSet p = load_param_files(project_data_dir() + "/params");
  p.apply(s.params);
  return p;
}

void check_all_used(const ParamSet& p) {
  const auto unused = p.unused_keys();
  if (!unused.empty()) {
    throw InputError(p.source(unused.front()) + ": " + unused.front() + ": a parameter no part of biped reads");
  }
}

const std::vector<std::pair<std::string, std::string>>& controller_keys_added_with_new_behaviour() {
  // Keys whose current default changes what the controller did before the key existed: a log
  // written then gets the value that reproduces its walk. Every other added key's default does.
  static const std::vector<std::pair<std::string, std::string>> keys = {
      {"controller.reactive.release_capture_gain", "0"},
      {"controller.stabilizer.ground_follow_gain_1_s", "0"},
      {"controller.stabilizer.ground_follow_dead_band_rad", "0"},
      {"controller.stabilizer.ground_follow_lead", "0"},
      {"controller.reactive.landing_edge_reference_at_sole_only", "false"},
      {"controller.reactive.landing_settle_in_landing_phase", "false"},
      {"controller.reactive.off_plan_damping_nms_rad", "0"},
      {"controller.reactive.retreat_at_release_deadline", "false"},
      {"controller.reactive.landing_height_from_feet", "false"},
      {"controller.reactive.off_plan_tilt_rad", "0"},
      {"controller.reactive.rise_to_stance_height", "false"},
      {"controller.reactive.rise_wait_max_extension", "1"},
      {"controller.ik_clamp_to_limits", "false"},
      {"controller.reactive.off_plan_force_difference_damping_ns_m", "0"},
      {"controller.reactive.off_plan_ground_follow_cop_fraction", "0"},
      {"controller.zmp_inward_offset_m", "0"},
      {"controller.reactive.off_plan_lead_at_rim", "false"},
  };
  return keys;
}

std::vector<std::string> add_missing_controller_defaults(ParamSet& from_log, const std::string& log_path) {
  std::vector<std::string> added;
  const ParamSet defaults = load_param_files(project_data_dir() + "/params");
  for (const ParamEntry& e : defaults.entries()) {
    if (e.key.rfind("controller.", 0) != 0 || from_log.has(e.key)) continue;
    const auto& before = controller_keys_added_with_new_behaviour();
    const auto it = std::find_if(before.begin(), before.end(), [&](const auto& kv) { return kv.first == e.key; });
    if (it != before.end()) {
      from_log.add(e.key, it->second, "the value before " + e.key + " existed, not in " + log_path);
      added.push_back(log_path + ": parameter " + e.key + " is not in the log (an older build wrote it): " + it->second +
                      ", the behaviour before it existed, is used (the current default is " + e.value_text + ")");
      continue;
    }
    from_log.add(e.key, e.value_text, "current default from " + e.source + ", not in " + log_path);
    added.push_back(log_path + ": parameter " + e.key + " is not in the log (an older build wrote it): the current default " +
                    e.value_text + " is used");
  }
  return added;
}

}  // namespace biped::app
