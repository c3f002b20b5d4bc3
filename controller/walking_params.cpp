#include "controller/walking_params.h"

#include <cmath>
#include <sstream>
#include <string>

#include "base/range_check.h"

namespace biped::controller {
namespace {

void check(bool ok, const std::string& key, double value, const std::string& expected) {
  check_input(ok, key, value, expected);
}

void range(const std::string& key, double v, double lo, double hi) { check_range(key, v, lo, hi); }

}  // namespace

void WalkPlanParams::validate() const {
  range("walk.start_s", start_s, 0.0, 100.0);
  check(steps >= 0 && steps <= 1000, "walk.steps", steps, "an integer in [0, 1000]");
  check(!step_lengths_m.empty(), "walk.step_lengths_m", 0, "at least one value");
  for (double l : step_lengths_m) range("walk.step_lengths_m", l, -0.5, 0.5);
  range("walk.step_width_m", step_width_m, 0.1, 0.5);
  range("walk.single_support_s", single_support_s, 0.2, 5.0);
  range("walk.double_support_s", double_support_s, 0.0, 5.0);
  check(first_swing_foot == 0 || first_swing_foot == 1, "walk.first_swing_foot", first_swing_foot,
        "right or left");
}

void StabilizerParams::validate() const {
  const std::string p = "controller.stabilizer.";
  range(p + "cog_position_gain", cog_position_gain, 0.0, 20.0);
  range(p + "cog_velocity_gain_s", cog_velocity_gain_s, 0.0, 5.0);
  range(p + "cog_velocity_filter_hz", cog_velocity_filter_hz, 0.1, 100.0);
  range(p + "max_zmp_correction_m", max_zmp_correction_m, 0.0, 0.3);
  range(p + "damping_nms_rad", damping_nms_rad, 1.0, 1e5);
  range(p + "damping_time_constant_s", damping_time_constant_s, 0.01, 100.0);
  range(p + "damping_limit_rad", damping_limit_rad, 0.0, 0.5);
  range(p + "damping_min_force_n", damping_min_force_n, 0.0, 1000.0);
  range(p + "force_difference_damping_ns_m", force_difference_damping_ns_m, 10.0, 1e7);
  range(p + "force_difference_time_constant_s", force_difference_time_constant_s, 0.01, 100.0);
  range(p + "force_difference_limit_m", force_difference_limit_m, 0.0, 0.1);
  range(p + "posture_gain_1_s", posture_gain_1_s, 0.0, 50.0);
  range(p + "posture_time_constant_s", posture_time_constant_s, 0.01, 100.0);
  range(p + "posture_limit_rad", posture_limit_rad, 0.0, 0.5);
  range(p + "ground_follow_gain_1_s", ground_follow_gain_1_s, 0.0, 200.0);
  range(p + "ground_follow_dead_band_rad", ground_follow_dead_band_rad, 0.0, 0.1);
  range(p + "ground_follow_lead", ground_follow_lead, 0.0, 5.0);
  range(p + "ground_follow_min_load", ground_follow_min_load, 0.0, 1.0);
  range(p + "ground_follow_cop_fraction", ground_follow_cop_fraction, 0.0, 1.0);
}

void ReactiveParams::validate() const {
  const std::string p = "controller.reactive.";
  range(p + "swing_mass_kg", swing_mass_kg, 0.01, 100.0);
  range(p + "swing_damping_ns_m", swing_damping_ns_m, 0.0, 1e5);
  range(p + "swing_stiffness_n_m", swing_stiffness_n_m, 0.0, 1e6);
  range(p + "swing_force_gain", swing_force_gain, 0.0, 10.0);
  range(p + "landing_vertical_force_gain", landing_vertical_force_gain, 0.0, 10.0);
  range(p + "max_displacement_m", max_displacement_m, 0.001, 0.2);
  range(p + "horizontal_detect_m", horizontal_detect_m, 1e-4, 0.2);
  range(p + "horizontal_release_m", horizontal_release_m, 0.0, horizontal_detect_m);
  range(p + "release_min_time_to_landing_s", release_min_time_to_landing_s, 0.0, 5.0);
  range(p + "retreat_m", retreat_m, 0.0, 0.2);
  range(p + "obstacle_clearance_m", obstacle_clearance_m, 0.0, 0.2);
  range(p + "replan_min_step_m", replan_min_step_m, -0.5, 0.5);
  range(p + "release_delay_max_s", release_delay_max_s, 0.0, 1.0);
  range(p + "release_capture_gain", release_capture_gain, 0.0, 2.0);
  range(p + "release_capture_max_m", release_capture_max_m, 0.0, 0.2);
  check(horizontal_release_ticks >= 1 && horizontal_release_ticks <= 200, p + "horizontal_release_ticks",
        horizontal_release_ticks, "an integer in [1, 200]");
  range(p + "vertical_detect_n", vertical_detect_n, 1.0, 2000.0);
  range(p + "vertical_release_n", vertical_release_n, 0.0, vertical_detect_n);
  check(min_hold_ticks >= 0 && min_hold_ticks <= 200, p + "min_hold_ticks", min_hold_ticks, "an integer in [0, 200]");
  range(p + "min_next_double_support_s", min_next_double_support_s, 0.0, 2.0);
  range(p + "min_late_double_support_s", min_late_double_support_s, 0.0, 2.0);
  range(p + "max_extension_s", max_extension_s, 0.0, 2.0);
  range(p + "landing_compliance_s", landing_compliance_s, 0.0, 2.0);
  range(p + "landing_flat_fraction", landing_flat_fraction, 0.0, 1.0);
  range(p + "landing_edge_damping_nms_rad", landing_edge_damping_nms_rad, 0.1, 1e5);
  range(p + "landing_edge_rate_limit_rad_s", landing_edge_rate_limit_rad_s, 0.0, 20.0);
  range(p + "landing_height_tolerance_m", landing_height_tolerance_m, 0.0, 0.5);
  range(p + "landing_time_tolerance_s", landing_time_tolerance_s, 0.0, 1.0);
  range(p + "landing_settle_speed_m_s", landing_settle_speed_m_s, 0.0, 1.0);
  range(p + "landing_settle_force_n", landing_settle_force_n, 0.0, 2000.0);
  range(p + "landing_settle_delay_s", landing_settle_delay_s, 0.0, 2.0);
  check(off_plan_force_difference_damping_ns_m == 0.0 ||
            (off_plan_force_difference_damping_ns_m >= 10.0 && off_plan_force_difference_damping_ns_m <= 1e7),
        p + "off_plan_force_difference_damping_ns_m", off_plan_force_difference_damping_ns_m,
        "0 (the stabilizer's force_difference_damping_ns_m) or in [10, 10000000]");
  range(p + "off_plan_ground_follow_cop_fraction", off_plan_ground_follow_cop_fraction, 0.0, 1.0);
  check(off_plan_damping_nms_rad == 0.0 || (off_plan_damping_nms_rad >= 1.0 && off_plan_damping_nms_rad <= 1e5),
        p + "off_plan_damping_nms_rad", off_plan_damping_nms_rad, "0 (off) or in [1, 100000]");
  range(p + "rise_to_stance_margin_m", rise_to_stance_margin_m, 0.0, 0.1);
  range(p + "rise_wait_max_extension", rise_wait_max_extension, 0.5, 1.0);
  range(p + "off_plan_tilt_rad", off_plan_tilt_rad, 0.0, 0.5);
  range(p + "off_plan_tilt_window_s", off_plan_tilt_window_s, 0.0, 2.0);
  check(tilted_damping_nms_rad == 0.0 || (tilted_damping_nms_rad >= 1.0 && tilted_damping_nms_rad <= 1e5),
        p + "tilted_damping_nms_rad", tilted_damping_nms_rad, "0 (off_plan_damping_nms_rad) or in [1, 100000]");
  swing_gains().validate();
  detector().validate();
}

FootAdmittanceGains ReactiveParams::swing_gains() const {
  FootAdmittanceGains g;
  for (int i = 0; i < 2; ++i) {
    g.axis[static_cast<std::size_t>(i)] = {swing_mass_kg, swing_damping_ns_m, swing_stiffness_n_m, swing_force_gain};
  }
  g.axis[2] = {swing_mass_kg, swing_damping_ns_m, swing_stiffness_n_m, 0.0};
  return g;
}

FootAdmittanceGains ReactiveParams::descent_gains() const {
  FootAdmittanceGains g = swing_gains();
  g.axis[2].force_gain = landing_vertical_force_gain;
  return g;
}

FootAdmittanceGains ReactiveParams::stance_gains() const {
  FootAdmittanceGains g;
  for (auto& a : g.axis) a = {swing_mass_kg, swing_damping_ns_m, swing_stiffness_n_m, 0.0};
  return g;
}

ContactDetectorParams ReactiveParams::detector() const {
  ContactDetectorParams d;
  d.horizontal_detect_m = horizontal_detect_m;
  d.horizontal_release_m = horizontal_release_m;
  d.horizontal_release_ticks = horizontal_release_ticks;
  d.vertical_detect_n = vertical_detect_n;
  d.vertical_release_n = vertical_release_n;
  d.min_hold_ticks = min_hold_ticks;
  return d;
}

SupportTimingParams ReactiveParams::timing(double control_period_s) const {
  SupportTimingParams t;
  t.dt_s = control_period_s;
  // Eq. (16) as the text means it (the rolling time kept), and its mirror for a late contact.
  t.rule = NextDoubleSupportRule::kKeepRollingEnd;
  t.min_next_double_support_s = min_next_double_support_s;
  t.late_rule = LateDoubleSupportRule::kShortenByTwiceTheDelay;
  t.min_late_double_support_s = min_late_double_support_s;
  // A contact one tick early is early. A late one counts from landing_time_tolerance_s on, as
  // for the landing phase: a landing a few ticks late (a held foot, a small retreat) keeps the
  // planned double support (measured: shortening it by 10 ms after a landing 2 ticks late made
  // paper_3cm fall with replan_min_step_m = -0.04).
  t.early_tolerance_s = 0.5 * control_period_s;
  t.late_tolerance_s = landing_time_tolerance_s;
  return t;
}

void ControllerParams::validate() const {
  const std::string p = "controller.";
  range(p + "com_height_m", com_height_m, 0.5, 0.9);
  range(p + "com_settle_s", com_settle_s, 0.0, 10.0);
  range(p + "ground_height_time_constant_s", ground_height_time_constant_s, 0.0, 10.0);
  range(p + "first_shift_s", first_shift_s, 0.05, 5.0);
  range(p + "final_shift_s", final_shift_s, 0.05, 5.0);
  range(p + "measured_state_gain", measured_state_gain, 0.0, 1.0);
  range(p + "measured_state_band_m", measured_state_band_m, 0.0, 1.0);
  range(p + "measured_state_band_m_s", measured_state_band_m_s, 0.0, 10.0);
  check(lookahead_steps >= 1 && lookahead_steps <= 12, p + "lookahead_steps", lookahead_steps,
        "an integer in [1, 12]");
  range(p + "zmp_forward_offset_m", zmp_forward_offset_m, -0.1, 0.1);
  range(p + "zmp_inward_offset_m", zmp_inward_offset_m, -0.05, 0.05);
  range(p + "support_margin_m", support_margin_m, 0.0, 0.05);
  pattern.validate();
  swing.validate();
  rolling.validate();
  attitude.validate();
  stabilizer.validate();
  reactive.validate();
}

}  // namespace biped::controller
