// Parameters of the walking controller: plain structs with inline defaults (repeated with the
// same values in data/params/controller.yaml, which is what the commands load) and validate()
// naming the bad key under its dotted name.
#pragma once

#include <vector>

#include "controller/attitude_estimator.h"
#include "controller/contact_detector.h"
#include "controller/foot_admittance.h"
#include "controller/pattern_generator.h"
#include "controller/swing_trajectory.h"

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

/// Stabilizer after the paper's Fig. 7 (Kajita et al. 2010; notes/pattern-generator.md 4).
struct StabilizerParams {
  bool enabled = true;
  /// ZMP feedback p_d = p_ref + cog_gain (x - x_ref) + cog_velocity_gain (x' - x'_ref).
  double cog_position_gain = 1.41;          ///< m of ZMP per m of COG error
  double cog_velocity_gain_s = 0.40;        ///< m of ZMP per m/s of COG velocity error
  double cog_velocity_filter_hz = 20.0;     ///< low-pass on the estimated COG velocity
  double max_zmp_correction_m = 0.05;       ///< |p_d - p_ref| limit per axis
  /// Foot damping control (eq. (18)): delta' = (tau_ref - tau) / D - delta / T, roll and pitch.
  double damping_nms_rad = 1000.0;  // higher than on HRP-2 (about 100): the simulated ankle has no rubber bush, so it is stiffer
  double damping_time_constant_s = 1.5;
  double damping_limit_rad = 0.17;
  double damping_min_force_n = 40.0;        ///< below this vertical force a foot relaxes to 0
  /// Foot force difference control: dz' = (df_ref - df) / D_z - dz / T_z (double support).
  double force_difference_damping_ns_m = 200000.0;  // stiff simulated contact: lower values chatter at the tick rate
  double force_difference_time_constant_s = 1.0;
  double force_difference_limit_m = 0.03;
  /// Body posture control from the IMU attitude: waist roll/pitch corrections.
  double posture_gain_1_s = 0.5;
  double posture_time_constant_s = 1.0;
  double posture_limit_rad = 0.1;
  /// Ground following: a stance sole that carries at least ground_follow_min_load of the weight
  /// with its centre of pressure inside ground_follow_cop_fraction of the sole rests on the
  /// ground around that centre, so its orientation seen from the IMU and the encoders is the
  /// ground's (or where the ground lets it tip to). The angle the damping holds, and the command
  /// with it, moves toward that orientation at ground_follow_gain_1_s, on the part of the
  /// difference beyond ground_follow_dead_band_rad, and besides turns by ground_follow_lead times
  /// the sole's own rotation since the previous tick while the sole, off the hold by more than the
  /// dead band, turns further away from it (it tips). The ankle then turns instead of the body: a sole that rests on a ridge, a
  /// fold or a step's edge and tips is driven down onto the ground instead of carrying the body
  /// with it, and on a sustained slope the body stays upright. The dead band leaves a sole that
  /// is flat where the plan expected it to the damping alone (without it, sensor noise makes the
  /// paper cases fall more often: 30 of 80 walks against 11). Measured in the README (random
  /// tile fields, folded tiles, slopes); gain 0 turns it off (the behaviour before it existed).
  /// At most 200 1/s: at the 5 ms tick that closes the whole difference in one tick.
  double ground_follow_gain_1_s = 40.0;
  double ground_follow_dead_band_rad = 0.003;
  double ground_follow_lead = 1.0;
  double ground_follow_min_load = 0.3;      ///< fraction of the robot's weight on the sole
  /// Of the sole's half length and half width; a foot that landed off the plan uses
  /// ReactiveParams::off_plan_ground_follow_cop_fraction instead.
  double ground_follow_cop_fraction = 0.6;

  void validate() const;
};

/// The paper's reactive swing-foot control (Sections III-IV) and its ablation switches.
///
/// Which admittance (eq. (17)) gains are on in which phase, and why:
///  - swing foot, horizontal x and y: ON and compliant (swing_* gains). A collision of the
///    swinging foot with the terrain then yields instead of pushing the robot over, and shows
///    up as the displacement x_c that eq. (22) detects.
///  - swing foot, vertical: OFF (K_f = 0) while the foot rises (the paper blocks the external
///    force in single support), ON (landing_vertical_force_gain) once it comes down: an early
///    or late touch-down on terrain the controller cannot see is absorbed for the tick or two
///    before eq. (23) detects it and the foot stops.
///  - stance foot (single support) and both feet in double support: OFF on every axis, so the
///    support is stiff; balance there is the stabilizer's job (damping and force difference
///    control). A displacement left from the swing decays to zero on the springs.
///  - landing phase, only after a landing off the planned ground (time or height): the sole's
///    roll and pitch are soft (edge damping below) for landing_compliance_s, so a flat sole on
///    an unseen slope turns flat on it instead of tipping the robot; and the foot that landed
///    reaches down if it is not touching the ground while it should carry weight.
///  - after a landing off the planned ground, until that foot lifts off again: its foot damping
///    (eq. (18)) is softer (off_plan_damping_nms_rad), so the sole keeps turning onto the tilted
///    or warped ground it found while it carries the body; on the planned ground it stays stiff.
///    In a double support with such a foot the force difference control is softer too
///    (off_plan_force_difference_damping_ns_m): the feet's heights follow the load sharing the
///    stabilizer asks for instead of where the plan put the ground. Its ground following takes
///    the sole as resting on the ground out to a wider centre of pressure
///    (off_plan_ground_follow_cop_fraction), and its lead turns the ankle with the sole beyond
///    that too, out to the rim (off_plan_lead_at_rim).
///  - after a landing on the plan whose loaded sole then tilts (off_plan_tilt_rad): softer still
///    (tilted_damping_nms_rad) until its lift-off; no landing phase (the sole is loaded already).
/// With phase_gains false the swing foot gets the stance gains (stiff, K_f = 0) too: nothing
/// yields, x_c stays 0 and no horizontal collision can be detected.
struct ReactiveParams {
  bool phase_gains = true;      ///< phase-dependent foot admittance (key component 1)
  bool swing_replan = true;     ///< stop on collision, retarget on release (Section III-B)
  bool update_timing = true;    ///< end single support on contact / extend it (eqs. (15)-(16))
  double swing_mass_kg = 1.5;           ///< M of eq. (17), swing foot x and y
  double swing_damping_ns_m = 150.0;    ///< D_T
  double swing_stiffness_n_m = 1500.0;  ///< K_T
  double swing_force_gain = 1.0;        ///< K_f
  double landing_vertical_force_gain = 1.0;  ///< K_f of the swing foot's z axis while it descends
  double max_displacement_m = 0.04;     ///< |x_c| limit per axis
  double horizontal_detect_m = 0.012;   ///< x_contact of eq. (22)
  double horizontal_release_m = 0.006;  ///< hysteresis: release below this
  /// A release later than this before the planned landing is not acted on: the foot stays
  /// stopped and lands where it is (there is no time left to carry it over the obstacle).
  double release_min_time_to_landing_s = 0.3;
  /// ... and from that time before the planned landing on, a foot still held by what it hit
  /// (stopped, not released) does not wait for a release any more: it retreats at once,
  /// retreat_m behind where it touched, and comes down in front of the obstacle. Waiting, a foot
  /// whose toe scrapes along the obstacle's top edge is never released and lands on that edge
  /// (paper_3cm with sensor noise, seeds 21-60: 9 falls in 40 waiting, 3 retreating). false: it
  /// waits (the behaviour before this key). Part of swing_replan.
  bool retreat_at_release_deadline = true;
  /// The height a swing comes down to (the end of its constant-velocity descent) is the mean of
  /// the heights the two feet stand at when it lifts off, each found by that foot's own landing,
  /// instead of the plan's: the controller cannot see the terrain, but its feet have felt it.
  /// With the plan's floor height every landing on a field of 0-3 cm tiles comes early, up to
  /// 3 cm above where the descent aims, at full speed. false: the plan's height (the behaviour
  /// before this key became the default).
  bool landing_height_from_feet = true;
  /// The stance foot's height counts as ground the swing crosses: the apex is swing_height_m
  /// above the higher of the two feet (not only of start and target), and a swing that starts
  /// more than rise_to_stance_margin_m below the stance foot first rises to within that margin
  /// of the stance foot's height before it moves forward (eq. (11) starts from there). The ground
  /// between a lower foot and a higher one is likely as high as the higher one (a step between
  /// tiles), and a toe that moves forward at once, low, catches its edge. Only the feet's own
  /// landing heights are used. The margin keeps the rise off on flat ground, where the feet
  /// differ by a millimetre or so (with 0 paper_3cm's held foot is released: its swing then moves
  /// forward a tick later). false: apex above start and target, forward from lift-off (the
  /// behaviour before this key).
  bool rise_to_stance_height = true;
  double rise_to_stance_margin_m = 0.003;
  /// That rise waits for the foot only while the leg is not stretched: once the swing leg's
  /// extension (Kinematics::leg_extension of the commanded sole, with the waist where the last
  /// tick put it) passes this, the foot moves forward at once. A foot in a hole behind the body
  /// (late_contact) would otherwise hold back while the body walks on, until its leg is out of
  /// reach: the knee straightens against its limit, the inverse kinematics fails and the foot
  /// jerks (falls with sensor noise). Measured: such a swing reached 0.954 with its solves
  /// failing; a swing lifting off flat ground is at about 0.93, one rising from a 3 cm fold peaked
  /// at 0.947 and solved (with 0.945 that fold's walk falls); the straight leg hanging down is
  /// 0.946 (the hip's joint offsets let a leg turned sideways reach further). 1: no limit (the
  /// behaviour before this key).
  double rise_wait_max_extension = 0.95;
  double retreat_m = 0.02;  ///< a foot not released lands this far behind where it touched
  /// A foot that landed in front of what stopped it (not released) remembers it: its next swing
  /// from there rises to the height at which the obstacle let go of it (or its apex) before it
  /// moves forward, and its apex is this much higher. Part of swing_replan.
  double obstacle_clearance_m = 0.02;
  /// Key component 2 at detection: the stop position of a detected horizontal contact goes to
  /// the pattern generator at once, so the COG slows for the short step before the foot is
  /// released or lands where it stopped (the paper's 3 cm case); a release then sends the new
  /// target (eq. (14)). Off: only the release target and the landing reach the pattern.
  bool replan_on_contact = true;
  /// ... but the landing position given to the pattern generator at detection is at least this
  /// far along the direction of the swing from the stance foot (m; negative: behind it). A
  /// rear foot stopped just after lift-off (well behind the stance foot) would otherwise send
  /// the COG back, and a release right after would have to throw it forward again.
  double replan_min_step_m = -0.05;
  /// On a release the single support (and the swing's descent) is extended by the time the foot
  /// was held, at most this, and the pattern generator told at once (key component 2: landing
  /// position and timing): the foot passes what it hit before it comes down, instead of
  /// landing on its far edge. Needs update_timing.
  double release_delay_max_s = 0.1;
  /// That later landing leaves the robot longer on the stance foot, and its centre of mass runs
  /// further toward the swing side (the lateral DCM diverges from the stance foot as e^(w t)).
  /// The landing target then moves outward by this fraction of the extra lateral DCM drift the
  /// delay adds (linear inverted pendulum about the stance foot, from the measured COG), at most
  /// release_capture_max_m, and goes to the pattern generator with the timing (the following
  /// steps keep their planned width). 0: no shift. Without it a late landing is caught on the
  /// sole's outer edge (13 of 18 noise falls of the paper cases, seeds 21-60, started there).
  double release_capture_gain = 0.3;
  double release_capture_max_m = 0.04;
  int horizontal_release_ticks = 6;
  double vertical_detect_n = 60.0;      ///< F_z contact of eq. (23)
  double vertical_release_n = 25.0;
  int min_hold_ticks = 4;               ///< no state change of an axis faster than this
  double min_next_double_support_s = 0.1;  ///< floor on eq. (16)'s shortened double support
  /// After a landing more than landing_time_tolerance_s late the next double support shrinks by
  /// twice the delay, to this floor. The body is ahead of a late foot: the sooner the other foot
  /// swings, the better (late_contact with sensor noise, seeds 21-60: 3 falls with 0.02 s, all
  /// tipping forward over the toe of the foot in the hole; none with 0.01 s; 35 with 0.05 s).
  double min_late_double_support_s = 0.01;
  double max_extension_s = 0.25;        ///< a late landing is forced after this extension
  /// Landing: for landing_compliance_s after a foot touches down it turns flat on the rim of
  /// its sole from vertical_release_n of load on (the stabilizer's edge damping), and with
  /// landing_hold_angle the angle it settles at becomes its reference for the rest of its
  /// support. With phase_gains false there is no landing phase: the foot is stiff as soon as it
  /// lands. Any supporting foot expected to carry more than landing_settle_force_n (with
  /// landing_settle_in_landing_phase: any foot in its landing phase) that carries less than
  /// vertical_release_n for landing_settle_delay_s (it bounced off at touch-down, or the ground
  /// is lower than where it stopped) is lowered at landing_settle_speed_m_s; only the foot that
  /// landed last does this. Without landing_settle_in_landing_phase a foot that bounced off early
  /// in the double support, when the weight is still on the other foot, stays in the air.
  double landing_compliance_s = 0.25;
  /// Edge damping in the landing phase: while the centre of pressure lies outside
  /// landing_flat_fraction of the sole's half length or width, the sole rests on an edge (not
  /// flat on the ground) and turns toward that edge at (excess x F_z) / landing_edge_damping,
  /// at most landing_edge_rate_limit, until it is flat. A centre of pressure on the rim where
  /// the stabilizer's reference also is (the ZMP saturated there) is not taken for an edge;
  /// with landing_edge_reference_at_sole_only, only when the desired ZMP is on this sole (in
  /// double support a desired ZMP still over the other foot puts this sole's reference on its
  /// rim too, and a sole resting on its heel on a step's edge would then never turn flat).
  double landing_flat_fraction = 0.7;
  double landing_edge_damping_nms_rad = 10.0;
  double landing_edge_rate_limit_rad_s = 1.5;
  /// The landing phase is entered only off the planned ground: a landing more than
  /// landing_height_tolerance_m above or below the planned height, or more than
  /// landing_time_tolerance_s off the planned time (on flat ground a landing is detected a few
  /// ticks late, a few millimetres low).
  double landing_height_tolerance_m = 0.005;
  double landing_time_tolerance_s = 0.03;
  bool landing_hold_angle = true;
  /// The landing edge damping turns the sole about the rim point it rests on, which stays on the
  /// ground (the sole centre, the foot's placement, moves with the turn); false: about its centre.
  bool landing_edge_pivot = true;
  bool landing_edge_reference_at_sole_only = true;
  bool landing_settle_in_landing_phase = true;
  double landing_settle_speed_m_s = 0.03;
  double landing_settle_force_n = 100.0;
  double landing_settle_delay_s = 0.03;  ///< ... after this long without touching
  /// Foot damping D_R (StabilizerParams::damping_nms_rad, eq. (18)) of a foot whose landing was
  /// off the plan (the landing phase's test: height or time beyond the tolerances above), from
  /// that landing to its lift-off; 0: the stance value for every foot (the behaviour before this
  /// key). A phase-dependent gain (key component 1), so only with phase_gains. A sole that lands
  /// on a tilted or warped tile, or across a step between tiles, must turn onto it while it
  /// carries the body: at 1000 N m s/rad a 5 cm centre-of-pressure error under 540 N turns it at
  /// 0.03 rad/s, and the body tips with it. On the planned ground the stiff value stays: 400 for
  /// every foot releases paper_3cm's foot, and 200 for every foot doubles the paper cases' falls
  /// with sensor noise. Measured in the README: random tile fields of tuning seeds 101-300, 116 of
  /// 200 walked against 39 without it.
  double off_plan_damping_nms_rad = 400.0;
  /// Foot force difference damping D_z (StabilizerParams::force_difference_damping_ns_m) in a
  /// double support while either foot's last landing was off the plan (as above); 0: the
  /// stabilizer's value always (the behaviour before this key). A phase-dependent gain, so only
  /// with phase_gains. At the stabilizer's 200000 N s/m the feet's heights move 2.5 mm/s for a
  /// 500 N error of the force difference: a foot that came down on a tile rim or a step between
  /// tiles does not take its share of the weight before the next lift-off, and the other foot
  /// carries the body on its rim. With 50000 (10 mm/s) the random tile fields of seeds 301-500
  /// (never looked at before this key) were walked 179 / 200 against 161 / 200, the tuning seeds
  /// 101-300 188 / 200 against 173; on the planned floor the stiff value stays: 100000 in every
  /// double support took the paper cases with sensor noise from 2 to 7 falls in 80.
  double off_plan_force_difference_damping_ns_m = 50000.0;
  /// The ground following's centre-of-pressure fraction (StabilizerParams::
  /// ground_follow_cop_fraction, 0.6) for a foot that landed off the plan, until its lift-off;
  /// 0: the stabilizer's. A sole flat on a tile that falls away outward carries a body that
  /// leans with it and a centre of pressure 60-70 % out (tuning seeds 115 and 266 fell after
  /// that): with 0.7 such a sole is followed. Measured: the random fields of seeds 101-300 191 / 200 against 188, the
  /// issue's 1-20 18 / 20 against 17; 0.7 for every foot (0.7 as the stabilizer's) did as well
  /// on the fields (192, 18) but took the paper cases with sensor noise (seeds 21-60) from 2 to
  /// 9 falls in 80 (this key: 2); 0.8 for every foot 190 and 19, 1.0 follows soles that tip on
  /// a rim (12 / 20 on 1-20).
  double off_plan_ground_follow_cop_fraction = 0.7;
  /// A foot that landed off the plan, until its lift-off: the ground following's lead
  /// (StabilizerParams::ground_follow_lead) also while its loaded sole's centre of pressure is
  /// beyond the ground following's fraction (on or near the rim, where the rest of the ground
  /// following does not engage). Such a sole pivots on its rim, or on a ridge or a corner of the
  /// unseen ground under it: with the lead the ankle turns with it, the sole comes down onto the
  /// ground and the body does not turn with it. False: the lead only where the ground following
  /// engages (the behaviour before the key). On every foot it also changed the paper cases (the
  /// stance sole on the floor, tipped by the held foot's push, then turns and paper_3cm's held
  /// foot is released over the block), hence off the plan only, a phase-dependent gain. Only the
  /// lead: the whole ground following out to the rim (off_plan_ground_follow_cop_fraction 1.0)
  /// takes a tipping sole's angle for the ground's (12 / 20 above). Measured in the README
  /// (random tile fields).
  bool off_plan_lead_at_rim = true;
  /// A landing within the tolerances above, on the plan, whose sole then tilts: within
  /// off_plan_tilt_window_s of its touch-down, while it carries more than
  /// StabilizerParams::ground_follow_min_load of the weight, the sole's roll or pitch (IMU +
  /// encoders, as ground following reads it) goes beyond off_plan_tilt_rad. The ground under it
  /// is then not the planned flat floor: the foot is treated as landed off the plan (no landing
  /// phase, it is already loaded) with the foot damping tilted_damping_nms_rad until it lifts
  /// off (0: off_plan_damping_nms_rad). Found on the sustained sideways slope (side_slope.yaml):
  /// the downhill foot lands flat, within 5 mm of the planned height, on its inner edge; as it
  /// takes the weight its sole turns 0.033 rad onto the slope and, stiff, takes the body with it
  /// (waist roll 0.02-0.05 rad outward in every single support on it) until the DCM runs out over
  /// the outer rim: with sensor noise (seeds 21-40) 20 falls in 20 without this (17 with the
  /// plan's landing height), none with it; with 150 or 300 N m s/rad instead of 200, 7 and 6.
  /// 0: off (the behaviour before this key). Only with phase_gains.
  double off_plan_tilt_rad = 0.015;
  double off_plan_tilt_window_s = 0.3;
  double tilted_damping_nms_rad = 200.0;

  void validate() const;
  FootAdmittanceGains swing_gains() const;
  FootAdmittanceGains descent_gains() const;
  FootAdmittanceGains stance_gains() const;
  ContactDetectorParams detector() const;
  /// The timing update of eqs. (15)-(16) (update_support_timing) with these settings.
  SupportTimingParams timing(double control_period_s) const;
};

/// Everything the walking controller needs besides the model.
struct ControllerParams {
  double com_height_m = 0.79;               ///< COG height above the stance soles while walking
  double com_settle_s = 0.5;                ///< time to move the COG from its initial height
  double ground_height_time_constant_s = 0.2;  ///< the COG follows a change of stance height this slowly
  double first_shift_s = 0.6;               ///< first double support (weight to the stance foot)
  double final_shift_s = 0.8;               ///< last double support (back to both feet)
  bool measured_state_at_landing = true;  ///< at each landing the pattern's reference COG is reset to the measured one ...
  double measured_state_gain = 1.0;       ///< ... by this fraction of the difference ...
  double measured_state_band_m = 0.003;   ///< ... beyond this dead band on the position ...
  double measured_state_band_m_s = 0.0;   ///< ... and this one on the velocity
  int lookahead_steps = 4;                  ///< single supports planned ahead (terminal rest after)
  double zmp_forward_offset_m = 0.01;       ///< planned ZMP ahead of the ankle, in the sole frame
  /// Planned ZMP this far from the ankle toward the other foot (in single support and as each
  /// double support's end points): the lateral sway is that much smaller and the sole keeps that
  /// much more room outward, the side a divergence on a tilted tile goes. 0.005 walks more of the
  /// random tile fields than 0 (README); logs recorded before the key existed replay with 0.
  double zmp_inward_offset_m = 0.005;
  double support_margin_m = 0.01;           ///< support polygon shrunk by this from the sole edges
  /// The whole-body inverse kinematics keeps every leg joint within its limits
  /// (LegIkOptions::clamp_to_limits): an out-of-reach sole target gives a straight knee and the
  /// closest pose instead of a knee bent backwards. false: unclamped iterates (the behaviour
  /// before this key; the servos then saw commands beyond the limits).
  bool ik_clamp_to_limits = true;
  PatternGeneratorParams pattern;
  SwingParams swing;
  StabilizerParams stabilizer;
  ReactiveParams reactive;
  RollingParams rolling;  ///< foot rolling (eqs. (6)-(7)); both pitches 0 = flat feet
  AttitudeEstimatorParams attitude;  ///< waist attitude: the ideal one of the sensor frame, or the filter

  void validate() const;
};

}  // namespace biped::controller
