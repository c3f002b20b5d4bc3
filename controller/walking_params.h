// Parameters of the walking controller: plain structs with inline defaults, each field declared
// once in its struct's visit (key, range, one-line doc; base/param_schema.h). The parameter
// files (data/params/controller.yaml: `biped params --yaml controller`), their binding (app/),
// validate() and `biped params` come from those declarations. How the parts work and why the
// defaults are what they are: docs/controller.md; what was measured: docs/experiments.md.
#pragma once

#include <optional>
#include <string>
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
/// feedback, foot damping (eq. (18)), foot force difference control, body posture control.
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
  }
};

/// The paper's reactive swing-foot control (Sections III-IV) and its ablation switches: the
/// admittance of eq. (17) with its phase-dependent gains, detection (eqs. (22)-(23)), stop /
/// release / replan, the timing update (eqs. (15)-(16)). Which admittance gains are on in which
/// phase, and why: docs/controller.md. The additions beyond the paper are the groups below.
struct ReactiveParams {
  bool phase_gains = true;
  bool swing_replan = true;
  bool update_timing = true;
  bool observe_only = false;
  double swing_mass_kg = 1.5;
  double swing_damping_ns_m = 150.0;
  double swing_stiffness_n_m = 1500.0;
  double swing_force_gain = 1.0;
  double landing_vertical_force_gain = 1.0;
  double sensor_foot_mass_kg = 0.0;
  double max_displacement_m = 0.04;
  double horizontal_detect_m = 0.012;
  double horizontal_release_m = 0.006;
  bool replan_on_contact = true;
  double replan_min_step_m = -0.05;
  int horizontal_release_ticks = 6;
  double vertical_detect_n = 60.0;
  double vertical_release_n = 25.0;
  int min_hold_ticks = 4;
  double min_next_double_support_s = 0.1;
  double min_late_double_support_s = 0.01;
  double max_extension_s = 0.25;
  std::string early_double_support = "keep_rolling";
  std::string late_double_support = "shorten";
  double landing_height_tolerance_m = 0.005;
  double landing_time_tolerance_s = 0.03;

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
    using params::Unit;
    v("phase_gains", p.phase_gains,
      "ablation switch (key component 1): phase-dependent foot admittance; false: the stance gains in every phase");
    v("swing_replan", p.swing_replan, "ablation switch: stop on a collision, retarget on its release (Section III-B)");
    v("update_timing", p.update_timing,
      "ablation switch: end single support at an early contact, extend it while none comes (eqs. (15)-(16))");
    v("observe_only", p.observe_only,
      "the detection (eqs. (22)-(23)) runs and is logged, but nothing acts on it: no stop, release, replan, early or "
      "extended landing (probe walks for biped tune)");
    v("swing_mass_kg", p.swing_mass_kg, {0.01, 100.0}, "M of eq. (17): the swing foot's admittance, x and y");
    v("swing_damping_ns_m", p.swing_damping_ns_m, {0.0, 1e5}, "D_T of eq. (17)");
    v("swing_stiffness_n_m", p.swing_stiffness_n_m, {0.0, 1e6}, "K_T of eq. (17)");
    v("swing_force_gain", p.swing_force_gain, {0.0, 10.0}, "K_f of eq. (17), x and y; 0: the force is blocked");
    v("landing_vertical_force_gain", p.landing_vertical_force_gain, {0.0, 10.0},
      "K_f of the swing foot's z axis while it comes down; 0: stiff");
    v("sensor_foot_mass_kg", p.sensor_foot_mass_kg, {0.0, 20.0},
      "the mass below each ankle sensor in the contact force estimate (the reading less this mass times g minus the "
      "planned foot acceleration); 0: the URDF's sole link; `biped calib --out` writes the mean of its two fits");
    v("max_displacement_m", p.max_displacement_m, {0.001, 0.2}, "limit on the admittance displacement |x_c| per axis");
    v("horizontal_detect_m", p.horizontal_detect_m, {1e-4, 0.2}, "x_contact of eq. (22): a collision beyond this |x_c|");
    v("horizontal_release_m", p.horizontal_release_m, {0.0, 0.2},
      "released below this |x_c| (hysteresis; at most horizontal_detect_m)");
    v("horizontal_release_ticks", p.horizontal_release_ticks, {1, 200}, "ticks below horizontal_release_m that confirm a release");
    v("replan_on_contact", p.replan_on_contact,
      "key component 2 at detection: the stop position goes to the pattern generator at once; false: at release or landing");
    v("replan_min_step_m", p.replan_min_step_m, {-0.5, 0.5},
      "... but at least this far along the swing from the stance foot (negative: behind it)");
    v("vertical_detect_n", p.vertical_detect_n, {1.0, 2000.0}, "F_z contact of eq. (23): a landing above this vertical force");
    v("vertical_release_n", p.vertical_release_n, {0.0, 2000.0},
      "loss of contact below this vertical force (hysteresis; at most vertical_detect_n)");
    v("min_hold_ticks", p.min_hold_ticks, {0, 200}, "no state change of a detection axis faster than this");
    v("min_next_double_support_s", p.min_next_double_support_s, {0.0, 2.0},
      "floor on eq. (16)'s shortened double support after an early contact");
    v("min_late_double_support_s", p.min_late_double_support_s, {0.0, 2.0},
      "after a landing later than landing_time_tolerance_s the double support shrinks by twice the delay, to this");
    v("max_extension_s", p.max_extension_s, {0.0, 2.0}, "a late landing is forced after single support was extended this long");
    v("early_double_support", p.early_double_support, params::OneOf{{"keep_rolling", "as_printed"}},
      "eq. (16) after an early contact: T_ds + 2 (T_land - T_contact), the rolling time the text keeps; as_printed: "
      "2 (T_land - T_contact)");
    v("late_double_support", p.late_double_support, params::OneOf{{"shorten", "as_printed"}},
      "eq. (16) after a late contact: T_ds - 2 (T_contact - T_land), floored; as_printed: T_ds");
    v("landing_height_tolerance_m", p.landing_height_tolerance_m, {0.0, 0.5},
      "off the planned ground: a landing this far above or below the planned height ...");
    v("landing_time_tolerance_s", p.landing_time_tolerance_s, {0.0, 1.0}, "... or this far off the planned time");
  }
};

/// Addition beyond the paper: what a held foot does besides eq. (14). A release too close to the
/// planned landing is not acted on (the foot retreats behind where it touched and lands there);
/// a foot still held at that deadline retreats at once; a release delays the landing by the time
/// the foot was held, with a sideways capture shift of the landing for the extra drift.
struct ReleaseParams {
  bool enabled = true;
  double min_time_to_landing_s = 0.3;
  bool retreat_at_deadline = true;
  bool retreat_on_held_contact = true;
  double retreat_m = 0.02;
  double delay_max_s = 0.1;
  double capture_gain = 0.3;
  double capture_max_m = 0.04;

  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    v("enabled", p.enabled, "this group on; false: every release retargets by eq. (14), the landing keeps its time");
    v("min_time_to_landing_s", p.min_time_to_landing_s, {0.0, 5.0},
      "a release later than this before the planned landing is not acted on: the foot lands where it stopped");
    v("retreat_at_deadline", p.retreat_at_deadline,
      "from then on a foot still held retreats at once and lands in front of the obstacle; false: it waits");
    v("retreat_on_held_contact", p.retreat_on_held_contact,
      "a vertical contact while a held foot is above where it was stopped is not a landing (the obstacle's face "
      "holds the toe): the foot retreats and lands in front of it; false: it lands there");
    v("retreat_m", p.retreat_m, {0.0, 0.2}, "a foot not released lands this far behind where it touched");
    v("delay_max_s", p.delay_max_s, {0.0, 1.0},
      "on a release the landing comes later by the time the foot was held, at most this (needs update_timing)");
    v("capture_gain", p.capture_gain, {0.0, 2.0},
      "... and its target moves outward by this fraction of the lateral DCM drift the delay adds; 0: no shift");
    v("capture_max_m", p.capture_max_m, {0.0, 0.2}, "... at most this far");
  }
};

/// Addition beyond the paper: the swing clears what the feet stand on. A swing comes down to
/// where the feet found the ground, its apex clears the stance foot and a lower foot rises to
/// that height before it moves forward, and a foot that landed in front
/// of an obstacle clears it on its next swing.
struct ClearanceParams {
  bool enabled = true;
  bool landing_height_from_feet = true;
  bool rise_to_stance_height = true;
  double rise_to_stance_margin_m = 0.003;
  double obstacle_clearance_m = 0.02;

  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    using params::Unit;
    v("enabled", p.enabled, "this group on; false: every swing as planned, toward the plan's height");
    v("landing_height_from_feet", p.landing_height_from_feet,
      "a swing comes down to the mean height both feet stood at when it lifted off; false: the plan's height");
    v("rise_to_stance_height", p.rise_to_stance_height,
      "the apex clears the stance foot too, and a lower foot rises to it before moving forward; false: forward at once");
    v("rise_to_stance_margin_m", p.rise_to_stance_margin_m, {0.0, 0.1}, "that rise only for a foot more than this below the stance foot");
    v("obstacle_clearance_m", p.obstacle_clearance_m, {0.0, 0.2},
      "after landing in front of an obstacle, the next swing rises to where it let go and its apex is this much higher "
      "(with swing_replan)");
  }
};

/// Addition beyond the paper: the landing phase after a landing off the planned ground (beyond
/// the reactive landing tolerances): the sole turns flat on the rim it rests on, about that rim,
/// and keeps the angle it settles at; the foot that landed last reaches down when it should carry
/// weight and does not touch. Needs phase_gains.
struct LandingParams {
  bool enabled = true;
  double compliance_s = 0.25;
  double flat_fraction = 0.7;
  double edge_damping_nms_rad = 10.0;
  double edge_rate_limit_rad_s = 1.5;
  bool hold_angle = true;
  bool edge_pivot = true;
  bool edge_reference_at_sole_only = true;
  bool settle_in_landing_phase = true;
  double settle_speed_m_s = 0.03;
  double settle_force_n = 100.0;
  double settle_delay_s = 0.03;

  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    using params::Unit;
    v("enabled", p.enabled, "this group on; false: no landing phase, no reaching down");
    v("compliance_s", p.compliance_s, {0.0, 2.0},
      "landing phase after a landing off the planned ground: the sole turns flat on its loaded rim this long");
    v("flat_fraction", p.flat_fraction, {0.0, 1.0},
      "landing phase: a centre of pressure beyond this fraction of the sole turns it toward that edge", Unit{"fraction of the sole"});
    v("edge_damping_nms_rad", p.edge_damping_nms_rad, {0.1, 1e5}, "... at (excess x F_z) / this");
    v("edge_rate_limit_rad_s", p.edge_rate_limit_rad_s, {0.0, 20.0}, "... at most this fast");
    v("hold_angle", p.hold_angle, "the angle found in the landing phase stays the sole's reference while it supports");
    v("edge_pivot", p.edge_pivot, "the landing phase turns the sole about the rim point it rests on; false: about its centre");
    v("edge_reference_at_sole_only", p.edge_reference_at_sole_only,
      "a rim reference excuses a rim centre of pressure only while the desired ZMP is on this sole");
    v("settle_in_landing_phase", p.settle_in_landing_phase, "a foot in its landing phase reaches down whatever its share of the weight");
    v("settle_speed_m_s", p.settle_speed_m_s, {0.0, 1.0},
      "a supporting foot not touching the ground while it should carry weight reaches down this fast ...");
    v("settle_force_n", p.settle_force_n, {0.0, 2000.0}, "... when it is expected to carry more than this ...");
    v("settle_delay_s", p.settle_delay_s, {0.0, 2.0}, "... and has not touched for this long");
  }
};

/// The compliance of the foot below the ankle sensor (HRP-2's rubber bushes), as the state
/// estimator models it: a loaded sole's plate sits closer to the ankle than the encoders say by
/// F_z / vertical stiffness and turns against it by the torque over the rotational stiffness, so
/// the estimator moves each sole by that before it places the waist on the stance sole(s). The
/// values come from the robot (`biped tune damping` identifies them from walk logs); 0 is a
/// rigid foot (no correction). Not an addition: a model of the robot, like its URDF.
struct FootModelParams {
  double vertical_stiffness_n_m = 0.0;
  double rotational_stiffness_nm_rad = 0.0;

  /// The parameter-file keys (controller.foot_model.*), each declared once.
  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    v("vertical_stiffness_n_m", p.vertical_stiffness_n_m, {0.0, 1e9},
      "the foot's vertical stiffness below the ankle sensor, per foot (0: rigid, no correction)");
    v("rotational_stiffness_nm_rad", p.rotational_stiffness_nm_rad, {0.0, 1e9},
      "its roll and pitch stiffness (0: rigid, no correction)");
  }
};

/// Addition beyond the paper: phase-dependent stabilizer gains for a foot that landed off the
/// plan (or whose on-plan landing then tilted), until its lift-off: softer foot damping and force
/// difference control, wider ground following. Needs phase_gains.
struct OffPlanParams {
  bool enabled = true;
  /// Empty (`inherit`): the value of the key named in the declaration.
  std::optional<double> damping_nms_rad = 400.0;
  std::optional<double> force_difference_damping_ns_m = 50000.0;
  std::optional<double> ground_follow_cop_fraction = 0.7;
  bool lead_at_rim = true;
  double tilt_rad = 0.015;
  double tilt_window_s = 0.3;
  std::optional<double> tilted_damping_nms_rad = 200.0;

  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    using params::Inherits;
    using params::Range;
    v("enabled", p.enabled, "this group on; false: the stabilizer's gains for every foot");
    v("damping_nms_rad", p.damping_nms_rad, {1.0, 1e5}, "foot damping D_R of a foot that landed off the plan, until its lift-off",
      Inherits{"controller.stabilizer.damping_nms_rad"});
    v("force_difference_damping_ns_m", p.force_difference_damping_ns_m, {10.0, 1e7},
      "force difference D_z in a double support with such a foot", Inherits{"controller.stabilizer.force_difference_damping_ns_m"});
    v("ground_follow_cop_fraction", p.ground_follow_cop_fraction, Range::above(0.0, 1.0),
      "such a foot's ground following out to this fraction of its sole", Inherits{"controller.ground_follow.cop_fraction"});
    v("lead_at_rim", p.lead_at_rim, "... and its lead beyond that fraction too (a sole pivoting on its rim turns without the body)");
    v("tilt_rad", p.tilt_rad, {0.0, 0.5}, "a foot landed on the plan whose loaded sole tilts beyond this counts as off the plan; 0: off");
    v("tilt_window_s", p.tilt_window_s, {0.0, 2.0}, "... when it tilts within this of its touch-down ...");
    v("tilted_damping_nms_rad", p.tilted_damping_nms_rad, {1.0, 1e5}, "... with this foot damping D_R until its lift-off",
      Inherits{"controller.off_plan.damping_nms_rad"});
  }
};

/// Addition beyond the paper: ground following. A loaded stance sole whose centre of pressure is
/// well inside it rests on the ground there: the angle its damping holds moves toward its roll
/// and pitch from the IMU and the encoders (and leads while it tips), so the ankle turns and the
/// body stays upright.
struct GroundFollowParams {
  bool enabled = true;
  double gain_1_s = 40.0;
  double dead_band_rad = 0.003;
  double lead = 1.0;
  double min_load = 0.3;
  double cop_fraction = 0.6;

  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    using params::Unit;
    v("enabled", p.enabled, "this group on; false: the damping holds the angle found at landing");
    v("gain_1_s", p.gain_1_s, {0.0, 200.0},
      "a loaded stance sole's held angle moves toward its angle from IMU + encoders this fast; 0: off");
    v("dead_band_rad", p.dead_band_rad, {0.0, 0.1}, "only on the difference beyond this");
    v("lead", p.lead, {0.0, 5.0}, "the command also turns by this times the sole's own rotation while it tips away; 0: no lead");
    v("min_load", p.min_load, {0.0, 1.0}, "while the sole carries this fraction of the robot's weight (also the tilt test's load)",
      Unit{"fraction of the weight"});
    v("cop_fraction", p.cop_fraction, {0.0, 1.0},
      "while its centre of pressure is within this fraction of the sole's half length and width", Unit{"fraction of the sole"});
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
  /// pattern.com_height_m is com_height_m (set where the parameters are bound).
  PatternGeneratorParams pattern;
  SwingParams swing;
  StabilizerParams stabilizer;
  ReactiveParams reactive;
  ReleaseParams release;
  ClearanceParams clearance;
  LandingParams landing;
  OffPlanParams off_plan;
  GroundFollowParams ground_follow;
  /// Which of the additions beyond the paper act (each also by its own `enabled`): all, none
  /// (the paper's method), or one of them (the paper's method plus it).
  std::string additions = "all";
  RollingParams rolling;
  AttitudeEstimatorParams attitude;
  FootModelParams foot_model;

  /// Every declared field against its declaration, then what involves several fields; throws
  /// biped::InputError naming the dotted key ("controller.reactive.horizontal_release_m").
  void validate() const;
  /// These parameters with every addition that `additions` leaves out switched off (its
  /// `enabled` false): what the controller runs with.
  ControllerParams with_additions_applied() const;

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
    v.group("pattern", p.pattern, "pattern generator (controller/pattern_generator.h)");
    v.group("swing", p.swing, "swing-foot trajectory (controller/swing_trajectory.h)");
    v.group("rolling", p.rolling, "foot rolling, eqs. (6)-(7); both 0: flat feet");
    v.group("attitude", p.attitude, "waist attitude for the estimate (controller/attitude_estimator.h)");
    v.group("foot_model", p.foot_model, "the foot's compliance below the ankle sensor, as the estimate corrects for it");
    v.group("stabilizer", p.stabilizer, "Kajita's stabilizer and ground following");
    v.group("reactive", p.reactive, "the paper's reactive swing-foot control (Sections III-IV)");
    v("additions", p.additions, params::OneOf{{"all", "none", "release", "clearance", "landing", "off_plan", "ground_follow"}},
      "the additions beyond the paper that act: all, none (the paper's method) or one (the paper's method plus it)");
    v.group("release", p.release, "addition: held feet, release deadline, retreat, release delay and capture");
    v.group("clearance", p.clearance, "addition: the swing clears the stance foot's height and remembered obstacles");
    v.group("landing", p.landing, "addition: the landing phase after an off-plan landing, reaching down");
    v.group("off_plan", p.off_plan, "addition: softer stabilizer gains for a foot that landed off the plan");
    v.group("ground_follow", p.ground_follow, "addition: a loaded stance sole follows the ground's orientation");
  }
};

}  // namespace biped::controller
