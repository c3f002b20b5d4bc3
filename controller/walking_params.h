// Parameters of the walking controller: plain structs with inline defaults, each field declared
// once in its struct's visit (key, range, one-line doc; base/param_schema.h). The parameter
// files (data/params/controller.yaml: `biped params --yaml controller`), their binding (app/),
// validate() and `biped params` come from those declarations. How the parts work and why the
// defaults are what they are: docs/controller.md; what was measured: docs/experiments.md.
#pragma once

#include <optional>
#include <vector>

#include "controller/attitude_estimator.h"
#include "controller/contact_detector.h"
#include "controller/foot_admittance.h"
#include "controller/pattern_generator.h"
#include "controller/swing_trajectory.h"
#include "base/param_schema.h"

namespace biped::controller {

/// The footstep plan, from the scenario's `walk` section.
struct WalkPlanParams {
  bool enabled = false;                    ///< false: stand still
  double start_s = 1.0;                    ///< stand this long before the first weight shift
  int steps = 0;                           ///< footprints after the initial stance
  std::vector<double> step_lengths_m{0.25};  ///< forward distance between footprints; last repeats
  double step_width_m = 0.19;              ///< lateral distance between the ankles
  double single_support_s = 0.7;
  double double_support_s = 0.2;
  int first_swing_foot = 0;                ///< Foot index: 0 right, 1 left

  void validate() const;
};

/// Stabilizer after the paper's Fig. 7 (Kajita et al. 2010; notes/pattern-generator.md 4): ZMP
/// feedback, foot damping (eq. (18)), foot force difference control, body posture control, and
/// ground following (docs/controller.md).
struct StabilizerParams {
  bool enabled = true;
  double cog_position_gain = 1.41;
  double cog_velocity_gain_s = 0.40;
  double cog_velocity_filter_hz = 20.0;
  double max_zmp_correction_m = 0.05;
  double damping_nms_rad = 1000.0;
  double damping_time_constant_s = 1.5;
  double damping_limit_rad = 0.17;
  double damping_min_force_n = 40.0;
  double force_difference_damping_ns_m = 200000.0;
  double force_difference_time_constant_s = 1.0;
  double force_difference_limit_m = 0.03;
  double posture_gain_1_s = 0.5;
  double posture_time_constant_s = 1.0;
  double posture_limit_rad = 0.1;
  double ground_follow_gain_1_s = 40.0;
  double ground_follow_dead_band_rad = 0.003;
  double ground_follow_lead = 1.0;
  double ground_follow_min_load = 0.3;
  double ground_follow_cop_fraction = 0.6;

  void validate() const;

  /// The parameter-file keys (controller.stabilizer.*), each declared once.
  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    using params::Unit;
    v("enabled", p.enabled, "the stabilizer on; false: the pattern's ZMP and COG open loop");
    v("cog_position_gain", p.cog_position_gain, {0.0, 20.0},
      "ZMP feedback p_d = p_ref + this (x - x_ref) + ...: ZMP per COG position error", Unit{"m/m"});
    v("cog_velocity_gain_s", p.cog_velocity_gain_s, {0.0, 5.0}, "... + this (x' - x'_ref): ZMP per COG velocity error");
    v("cog_velocity_filter_hz", p.cog_velocity_filter_hz, {0.1, 100.0}, "cut-off of the low-pass on the estimated COG velocity");
    v("max_zmp_correction_m", p.max_zmp_correction_m, {0.0, 0.3}, "limit on |p_d - p_ref| per axis");
    v("damping_nms_rad", p.damping_nms_rad, {1.0, 1e5}, "foot damping D_R of eq. (18), ankle roll and pitch");
    v("damping_time_constant_s", p.damping_time_constant_s, {0.01, 100.0},
      "foot damping: time constant of the return to the held angle");
    v("damping_limit_rad", p.damping_limit_rad, {0.0, 0.5}, "foot damping: limit on its angle per axis");
    v("damping_min_force_n", p.damping_min_force_n, {0.0, 1000.0}, "below this vertical force a foot's damping relaxes to 0");
    v("force_difference_damping_ns_m", p.force_difference_damping_ns_m, {10.0, 1e7},
      "foot force difference control D_z (double support)");
    v("force_difference_time_constant_s", p.force_difference_time_constant_s, {0.01, 100.0},
      "force difference control: time constant T_z");
    v("force_difference_limit_m", p.force_difference_limit_m, {0.0, 0.1}, "force difference control: limit on the height difference");
    v("posture_gain_1_s", p.posture_gain_1_s, {0.0, 50.0}, "body posture control: waist roll / pitch correction rate from the IMU");
    v("posture_time_constant_s", p.posture_time_constant_s, {0.01, 100.0}, "body posture control: time constant");
    v("posture_limit_rad", p.posture_limit_rad, {0.0, 0.5}, "body posture control: limit on the correction");
    v("ground_follow_gain_1_s", p.ground_follow_gain_1_s, {0.0, 200.0},
      "ground following: a loaded stance sole's held angle moves toward its angle from IMU + encoders this fast; 0: off");
    v("ground_follow_dead_band_rad", p.ground_follow_dead_band_rad, {0.0, 0.1},
      "ground following: only on the difference beyond this");
    v("ground_follow_lead", p.ground_follow_lead, {0.0, 5.0},
      "ground following: the command also turns by this times the sole's own rotation while it tips away; 0: no lead");
    v("ground_follow_min_load", p.ground_follow_min_load, {0.0, 1.0},
      "ground following: while the sole carries this fraction of the robot's weight", Unit{"fraction of the weight"});
    v("ground_follow_cop_fraction", p.ground_follow_cop_fraction, {0.0, 1.0},
      "ground following: while its centre of pressure is within this fraction of the sole's half length and width",
      Unit{"fraction of the sole"});
  }
};

/// The paper's reactive swing-foot control (Sections III-IV), its ablation switches, and the
/// terrain adaptations after it. Which admittance gains are on in which phase, and why:
/// docs/controller.md.
struct ReactiveParams {
  bool phase_gains = true;
  bool swing_replan = true;
  bool update_timing = true;
  double swing_mass_kg = 1.5;
  double swing_damping_ns_m = 150.0;
  double swing_stiffness_n_m = 1500.0;
  double swing_force_gain = 1.0;
  double landing_vertical_force_gain = 1.0;
  double max_displacement_m = 0.04;
  double horizontal_detect_m = 0.012;
  double horizontal_release_m = 0.006;
  double release_min_time_to_landing_s = 0.3;
  bool retreat_at_release_deadline = true;
  bool landing_height_from_feet = true;
  bool rise_to_stance_height = true;
  double rise_to_stance_margin_m = 0.003;
  double rise_wait_max_extension = 0.95;
  double retreat_m = 0.02;
  double obstacle_clearance_m = 0.02;
  bool replan_on_contact = true;
  double replan_min_step_m = -0.05;
  double release_delay_max_s = 0.1;
  double release_capture_gain = 0.3;
  double release_capture_max_m = 0.04;
  int horizontal_release_ticks = 6;
  double vertical_detect_n = 60.0;
  double vertical_release_n = 25.0;
  int min_hold_ticks = 4;
  double min_next_double_support_s = 0.1;
  double min_late_double_support_s = 0.01;
  double max_extension_s = 0.25;
  double landing_compliance_s = 0.25;
  double landing_flat_fraction = 0.7;
  double landing_edge_damping_nms_rad = 10.0;
  double landing_edge_rate_limit_rad_s = 1.5;
  double landing_height_tolerance_m = 0.005;
  double landing_time_tolerance_s = 0.03;
  bool landing_hold_angle = true;
  bool landing_edge_pivot = true;
  bool landing_edge_reference_at_sole_only = true;
  bool landing_settle_in_landing_phase = true;
  double landing_settle_speed_m_s = 0.03;
  double landing_settle_force_n = 100.0;
  double landing_settle_delay_s = 0.03;
  /// The off-plan gains: empty (`inherit`) takes the value named in the declaration below.
  std::optional<double> off_plan_damping_nms_rad = 400.0;
  std::optional<double> off_plan_force_difference_damping_ns_m = 50000.0;
  std::optional<double> off_plan_ground_follow_cop_fraction = 0.7;
  bool off_plan_lead_at_rim = true;
  double off_plan_tilt_rad = 0.015;
  double off_plan_tilt_window_s = 0.3;
  std::optional<double> tilted_damping_nms_rad = 200.0;

  void validate() const;
  FootAdmittanceGains swing_gains() const;
  FootAdmittanceGains descent_gains() const;
  FootAdmittanceGains stance_gains() const;
  ContactDetectorParams detector() const;
  /// The timing update of eqs. (15)-(16) (update_support_timing) with these settings.
  SupportTimingParams timing(double control_period_s) const;

  /// The parameter-file keys (controller.reactive.*), each declared once.
  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    using params::Inherits;
    using params::Range;
    using params::Unit;
    v("phase_gains", p.phase_gains,
      "ablation switch (key component 1): phase-dependent foot admittance; false: the stance gains in every phase");
    v("swing_replan", p.swing_replan, "ablation switch: stop on a collision, retarget on its release (Section III-B)");
    v("update_timing", p.update_timing,
      "ablation switch: end single support at an early contact, extend it while none comes (eqs. (15)-(16))");
    v("swing_mass_kg", p.swing_mass_kg, {0.01, 100.0}, "M of eq. (17): the swing foot's admittance, x and y");
    v("swing_damping_ns_m", p.swing_damping_ns_m, {0.0, 1e5}, "D_T of eq. (17)");
    v("swing_stiffness_n_m", p.swing_stiffness_n_m, {0.0, 1e6}, "K_T of eq. (17)");
    v("swing_force_gain", p.swing_force_gain, {0.0, 10.0}, "K_f of eq. (17), x and y; 0: the force is blocked");
    v("landing_vertical_force_gain", p.landing_vertical_force_gain, {0.0, 10.0},
      "K_f of the swing foot's z axis while it comes down; 0: stiff");
    v("max_displacement_m", p.max_displacement_m, {0.001, 0.2}, "limit on the admittance displacement |x_c| per axis");
    v("horizontal_detect_m", p.horizontal_detect_m, {1e-4, 0.2}, "x_contact of eq. (22): a collision beyond this |x_c|");
    v("horizontal_release_m", p.horizontal_release_m, {0.0, 0.2},
      "released below this |x_c| (hysteresis; at most horizontal_detect_m)");
    v("horizontal_release_ticks", p.horizontal_release_ticks, {1, 200}, "ticks below horizontal_release_m that confirm a release");
    v("release_min_time_to_landing_s", p.release_min_time_to_landing_s, {0.0, 5.0},
      "a release later than this before the planned landing is not acted on: the foot lands where it stopped");
    v("retreat_at_release_deadline", p.retreat_at_release_deadline,
      "from then on a foot still held retreats at once and lands in front of the obstacle; false: it waits");
    v("landing_height_from_feet", p.landing_height_from_feet,
      "a swing comes down to the mean height both feet stood at when it lifted off; false: the plan's height");
    v("rise_to_stance_height", p.rise_to_stance_height,
      "the apex clears the stance foot too, and a lower foot rises to it before moving forward; false: forward at once");
    v("rise_to_stance_margin_m", p.rise_to_stance_margin_m, {0.0, 0.1}, "that rise only for a foot more than this below the stance foot");
    v("rise_wait_max_extension", p.rise_wait_max_extension, {0.5, 1.0},
      "that rise waits only while the swing leg's extension (hip-ankle distance / reach) is below this; 1: no limit",
      Unit{"fraction of reach"});
    v("release_delay_max_s", p.release_delay_max_s, {0.0, 1.0},
      "on a release the landing comes later by the time the foot was held, at most this (needs update_timing)");
    v("release_capture_gain", p.release_capture_gain, {0.0, 2.0},
      "... and its target moves outward by this fraction of the lateral DCM drift the delay adds; 0: no shift");
    v("release_capture_max_m", p.release_capture_max_m, {0.0, 0.2}, "... at most this far");
    v("replan_on_contact", p.replan_on_contact,
      "key component 2 at detection: the stop position goes to the pattern generator at once; false: at release or landing");
    v("replan_min_step_m", p.replan_min_step_m, {-0.5, 0.5},
      "... but at least this far along the swing from the stance foot (negative: behind it)");
    v("retreat_m", p.retreat_m, {0.0, 0.2}, "a foot not released lands this far behind where it touched");
    v("obstacle_clearance_m", p.obstacle_clearance_m, {0.0, 0.2},
      "after landing in front of an obstacle, the next swing rises to where it let go and its apex is this much higher");
    v("vertical_detect_n", p.vertical_detect_n, {1.0, 2000.0}, "F_z contact of eq. (23): a landing above this vertical force");
    v("vertical_release_n", p.vertical_release_n, {0.0, 2000.0},
      "loss of contact below this vertical force (hysteresis; at most vertical_detect_n)");
    v("min_hold_ticks", p.min_hold_ticks, {0, 200}, "no state change of a detection axis faster than this");
    v("min_next_double_support_s", p.min_next_double_support_s, {0.0, 2.0},
      "floor on eq. (16)'s shortened double support after an early contact");
    v("min_late_double_support_s", p.min_late_double_support_s, {0.0, 2.0},
      "after a landing later than landing_time_tolerance_s the double support shrinks by twice the delay, to this");
    v("max_extension_s", p.max_extension_s, {0.0, 2.0}, "a late landing is forced after single support was extended this long");
    v("landing_compliance_s", p.landing_compliance_s, {0.0, 2.0},
      "landing phase after a landing off the planned ground: the sole turns flat on its loaded rim this long");
    v("landing_flat_fraction", p.landing_flat_fraction, {0.0, 1.0},
      "landing phase: a centre of pressure beyond this fraction of the sole turns it toward that edge", Unit{"fraction of the sole"});
    v("landing_edge_damping_nms_rad", p.landing_edge_damping_nms_rad, {0.1, 1e5}, "... at (excess x F_z) / this");
    v("landing_edge_rate_limit_rad_s", p.landing_edge_rate_limit_rad_s, {0.0, 20.0}, "... at most this fast");
    v("landing_hold_angle", p.landing_hold_angle, "the angle found in the landing phase stays the sole's reference while it supports");
    v("landing_edge_pivot", p.landing_edge_pivot, "the landing phase turns the sole about the rim point it rests on; false: about its centre");
    v("landing_edge_reference_at_sole_only", p.landing_edge_reference_at_sole_only,
      "a rim reference excuses a rim centre of pressure only while the desired ZMP is on this sole");
    v("landing_settle_in_landing_phase", p.landing_settle_in_landing_phase,
      "a foot in its landing phase reaches down whatever its share of the weight");
    v("landing_height_tolerance_m", p.landing_height_tolerance_m, {0.0, 0.5},
      "off the planned ground: a landing this far above or below the planned height ...");
    v("landing_time_tolerance_s", p.landing_time_tolerance_s, {0.0, 1.0}, "... or this far off the planned time");
    v("landing_settle_speed_m_s", p.landing_settle_speed_m_s, {0.0, 1.0},
      "a supporting foot not touching the ground while it should carry weight reaches down this fast ...");
    v("landing_settle_force_n", p.landing_settle_force_n, {0.0, 2000.0}, "... when it is expected to carry more than this ...");
    v("landing_settle_delay_s", p.landing_settle_delay_s, {0.0, 2.0}, "... and has not touched for this long");
    v("off_plan_damping_nms_rad", p.off_plan_damping_nms_rad, {1.0, 1e5},
      "foot damping D_R of a foot that landed off the plan, until its lift-off (with phase_gains)",
      Inherits{"controller.stabilizer.damping_nms_rad"});
    v("off_plan_force_difference_damping_ns_m", p.off_plan_force_difference_damping_ns_m, {10.0, 1e7},
      "force difference D_z in a double support with such a foot (with phase_gains)",
      Inherits{"controller.stabilizer.force_difference_damping_ns_m"});
    v("off_plan_ground_follow_cop_fraction", p.off_plan_ground_follow_cop_fraction, Range::above(0.0, 1.0),
      "such a foot's ground following out to this fraction of its sole",
      Inherits{"controller.stabilizer.ground_follow_cop_fraction"});
    v("off_plan_lead_at_rim", p.off_plan_lead_at_rim,
      "... and its lead beyond that fraction too (a sole pivoting on its rim turns without the body)");
    v("off_plan_tilt_rad", p.off_plan_tilt_rad, {0.0, 0.5},
      "a foot landed on the plan whose loaded sole tilts beyond this counts as off the plan; 0: off (with phase_gains)");
    v("off_plan_tilt_window_s", p.off_plan_tilt_window_s, {0.0, 2.0}, "... when it tilts within this of its touch-down ...");
    v("tilted_damping_nms_rad", p.tilted_damping_nms_rad, {1.0, 1e5}, "... with this foot damping D_R until its lift-off",
      Inherits{"controller.reactive.off_plan_damping_nms_rad"});
  }
};

/// Everything the walking controller needs besides the model.
struct ControllerParams {
  /// The parameter files' section of these parameters ("controller.com_height_m", ...).
  static constexpr const char* kKeyPrefix = "controller";

  double com_height_m = 0.79;
  double com_settle_s = 0.5;
  double ground_height_time_constant_s = 0.2;
  double first_shift_s = 0.6;
  double final_shift_s = 0.8;
  bool measured_state_at_landing = true;
  double measured_state_gain = 1.0;
  double measured_state_band_m = 0.003;
  double measured_state_band_m_s = 0.0;
  int lookahead_steps = 4;
  double zmp_forward_offset_m = 0.01;
  double zmp_inward_offset_m = 0.005;
  double support_margin_m = 0.01;
  bool ik_clamp_to_limits = true;
  /// pattern.com_height_m is com_height_m (set where the parameters are bound).
  PatternGeneratorParams pattern;
  SwingParams swing;
  StabilizerParams stabilizer;
  ReactiveParams reactive;
  RollingParams rolling;
  AttitudeEstimatorParams attitude;

  /// Every declared field against its declaration, then what involves several fields; throws
  /// biped::InputError naming the dotted key ("controller.reactive.horizontal_release_m").
  void validate() const;

  /// The parameter-file keys (controller.*), each declared once.
  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    v("com_height_m", p.com_height_m, {0.5, 0.9}, "COG height above the stance soles while walking");
    v("com_settle_s", p.com_settle_s, {0.0, 10.0}, "time to bring the COG from its initial height");
    v("ground_height_time_constant_s", p.ground_height_time_constant_s, {0.0, 10.0},
      "the COG follows a change of the stance soles' height this slowly");
    v("first_shift_s", p.first_shift_s, {0.05, 5.0}, "first double support: the weight onto the stance foot");
    v("final_shift_s", p.final_shift_s, {0.05, 5.0}, "last double support: the weight back onto both feet");
    v("measured_state_at_landing", p.measured_state_at_landing,
      "at each landing the pattern's reference COG is put on the measured one ...");
    v("measured_state_gain", p.measured_state_gain, {0.0, 1.0}, "... by this fraction of the difference ...");
    v("measured_state_band_m", p.measured_state_band_m, {0.0, 1.0}, "... beyond this dead band on the position ...");
    v("measured_state_band_m_s", p.measured_state_band_m_s, {0.0, 10.0}, "... and this one on the velocity");
    v("lookahead_steps", p.lookahead_steps, {1, 12}, "single supports planned ahead; the COG comes to rest after them");
    v("zmp_forward_offset_m", p.zmp_forward_offset_m, {-0.1, 0.1}, "planned ZMP this far ahead of the ankle, in the sole frame");
    v("zmp_inward_offset_m", p.zmp_inward_offset_m, {-0.05, 0.05}, "... and this far from it toward the other foot");
    v("support_margin_m", p.support_margin_m, {0.0, 0.05}, "support polygon shrunk by this from the sole edges");
    v("ik_clamp_to_limits", p.ik_clamp_to_limits,
      "the leg IK keeps every joint within its limits (out of reach: knee straight); false: unclamped");
    v.group("pattern", p.pattern, "pattern generator (controller/pattern_generator.h)");
    v.group("swing", p.swing, "swing-foot trajectory (controller/swing_trajectory.h)");
    v.group("rolling", p.rolling, "foot rolling, eqs. (6)-(7); both 0: flat feet");
    v.group("attitude", p.attitude, "waist attitude for the estimate (controller/attitude_estimator.h)");
    v.group("stabilizer", p.stabilizer, "Kajita's stabilizer and ground following");
    v.group("reactive", p.reactive, "the paper's reactive swing-foot control (Sections III-IV) and the terrain adaptations");
  }
};

}  // namespace biped::controller
