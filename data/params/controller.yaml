# Walking controller parameters, with their defaults. GENERATED from the declarations (the visit of
# each parameter struct, controller/walking_params.h and the controller headers it includes) by
#   biped params --yaml controller > data/params/controller.yaml
# Edit the declarations and regenerate; tests/app/params_test.cpp checks that this file is
# what they give. Each key's comment: what it does (unit, allowed values). `biped params KEY`
# prints the same; docs/controller.md says how the parts work.
controller:
  # COG height above the stance soles while walking  (m, [0.5, 0.9])
  com_height_m: 0.79
  # time to bring the COG from its initial height  (s, [0, 10])
  com_settle_s: 0.5
  # the COG follows a change of the stance soles' height this slowly  (s, [0, 10])
  ground_height_time_constant_s: 0.2
  # first double support: the weight onto the stance foot  (s, [0.05, 5])
  first_shift_s: 0.6
  # last double support: the weight back onto both feet  (s, [0.05, 5])
  final_shift_s: 0.8
  # at each landing the pattern's reference COG is put on the measured one ...
  measured_state_at_landing: true
  # ... by this fraction of the difference ...  ([0, 1])
  measured_state_gain: 1.0
  # ... beyond this dead band on the position ...  (m, [0, 1])
  measured_state_band_m: 0.003
  # ... and this one on the velocity  (m/s, [0, 10])
  measured_state_band_m_s: 0.0
  # single supports planned ahead; the COG comes to rest after them  (integer in [1, 12])
  lookahead_steps: 4
  # planned ZMP this far ahead of the ankle, in the sole frame  (m, [-0.1, 0.1])
  zmp_forward_offset_m: 0.01
  # ... and this far from it toward the other foot  (m, [-0.05, 0.05])
  zmp_inward_offset_m: 0.005
  # support polygon shrunk by this from the sole edges  (m, [0, 0.05])
  support_margin_m: 0.01
  pattern:  # pattern generator (controller/pattern_generator.h)
    # magnitude of the fast pole of the ZMP feedback: poles {-w, -w, -this}  (1/s, [0.1, 1000])
    feedback_fast_pole_per_s: 50.0
    # a replan starts from the ideal state now (current), or as the paper does from the one at the start of the current phase, the feedback absorbing the feed forward's jump (phase_start)  (one of current | phase_start)
    replan_from: current
  swing:  # swing-foot trajectory (controller/swing_trajectory.h)
    # apex above the higher of the start and target soles  (m, (0, 0.3])
    swing_height_m: 0.035
    # constant vertical speed before (and after) the planned landing  (m/s, (0, 2])
    descent_speed_m_s: 0.25
    # duration of that constant-speed descent  (s, [0, 1])
    constant_descent_s: 0.06
    # share of [lift-off, start of the constant descent] spent rising to the apex  ([0.01, 0.99])
    lift_fraction: 0.5
    # the horizontal motion ends this long before the planned landing (eq. (14) too); 0: at the landing  (s, [0, 1])
    horizontal_end_before_landing_s: 0.05
    # t_stop of eq. (13): a stopped axis comes to rest in this time  (s, (0, 1])
    stop_time_s: 0.05
    # v_lim of eq. (14) after a release  (m/s, (0, 5])
    release_speed_limit_m_s: 2.0
    # a late landing keeps descending down to this far below the planned height, then holds  (m, [0, 0.3])
    late_descent_limit_m: 0.05
  rolling:  # foot rolling, eqs. (6)-(7); both 0: flat feet
    # sole pitch at lift-off, about the toe (+ toe down); 0: flat  (rad, [0, 0.8])
    toe_off_pitch_rad: 0.0
    # sole pitch at touch-down, about the heel (- toe up); 0: flat  (rad, [-0.8, 0])
    heel_strike_pitch_rad: 0.0
  attitude:  # waist attitude for the estimate (controller/attitude_estimator.h)
    # filter: rate at which the accelerometer pulls the gyro-integrated tilt back; 0: gyro only  (1/s, [0, 100])
    accel_correction_gain_1_s: 0.01
    # filter: the accelerometer corrects only while its magnitude is within this of g  (m/s^2, [0.000001, 100])
    accel_gate_m_s2: 1.5
  foot_model:  # the foot's compliance below the ankle sensor, as the estimate corrects for it
    # the foot's vertical stiffness below the ankle sensor, per foot (0: rigid, no correction)  (N/m, [0, 1000000000])
    vertical_stiffness_n_m: 0.0
    # its roll and pitch stiffness (0: rigid, no correction)  (N m/rad, [0, 1000000000])
    rotational_stiffness_nm_rad: 0.0
  stabilizer:  # Kajita's stabilizer and ground following
    # the stabilizer on; false: the pattern's ZMP and COG open loop
    enabled: true
    # ZMP feedback p_d = p_ref + this (x - x_ref) + ...: ZMP per COG position error  (m/m, [0, 20])
    cog_position_gain: 1.41
    # ... + this (x' - x'_ref): ZMP per COG velocity error  (s, [0, 5])
    cog_velocity_gain_s: 0.4
    # cut-off of the low-pass on the estimated COG velocity  (Hz, [0.1, 100])
    cog_velocity_filter_hz: 20.0
    # limit on |p_d - p_ref| per axis  (m, [0, 0.3])
    max_zmp_correction_m: 0.05
    # foot damping D_R of eq. (18), ankle roll and pitch  (N m s/rad, [1, 100000])
    damping_nms_rad: 1000.0
    # foot damping: time constant of the return to the held angle  (s, [0.01, 100])
    damping_time_constant_s: 1.5
    # foot damping: limit on its angle per axis  (rad, [0, 0.5])
    damping_limit_rad: 0.17
    # below this vertical force a foot's damping relaxes to 0  (N, [0, 1000])
    damping_min_force_n: 40.0
    # foot force difference control D_z (double support)  (N s/m, [10, 10000000])
    force_difference_damping_ns_m: 200000.0
    # force difference control: time constant T_z  (s, [0.01, 100])
    force_difference_time_constant_s: 1.0
    # force difference control: limit on the height difference  (m, [0, 0.1])
    force_difference_limit_m: 0.03
    # body posture control: waist roll / pitch correction rate from the IMU  (1/s, [0, 50])
    posture_gain_1_s: 0.5
    # body posture control: time constant  (s, [0.01, 100])
    posture_time_constant_s: 1.0
    # body posture control: limit on the correction  (rad, [0, 0.5])
    posture_limit_rad: 0.1
  reactive:  # the paper's reactive swing-foot control (Sections III-IV)
    # ablation switch (key component 1): phase-dependent foot admittance; false: the stance gains in every phase
    phase_gains: true
    # ablation switch: stop on a collision, retarget on its release (Section III-B)
    swing_replan: true
    # ablation switch: end single support at an early contact, extend it while none comes (eqs. (15)-(16))
    update_timing: true
    # the detection (eqs. (22)-(23)) runs and is logged, but nothing acts on it: no stop, release, replan, early or extended landing (probe walks for biped tune)
    observe_only: false
    # M of eq. (17): the swing foot's admittance, x and y  (kg, [0.01, 100])
    swing_mass_kg: 1.5
    # D_T of eq. (17)  (N s/m, [0, 100000])
    swing_damping_ns_m: 150.0
    # K_T of eq. (17)  (N/m, [0, 1000000])
    swing_stiffness_n_m: 1500.0
    # K_f of eq. (17), x and y; 0: the force is blocked  ([0, 10])
    swing_force_gain: 1.0
    # K_f of the swing foot's z axis while it comes down; 0: stiff  ([0, 10])
    landing_vertical_force_gain: 1.0
    # the mass below each ankle sensor in the contact force estimate (the reading less this mass times g minus the planned foot acceleration); 0: the URDF's sole link; `biped calib --out` writes the mean of its two fits  (kg, [0, 20])
    sensor_foot_mass_kg: 0.0
    # limit on the admittance displacement |x_c| per axis  (m, [0.001, 0.2])
    max_displacement_m: 0.04
    # x_contact of eq. (22): a collision beyond this |x_c|  (m, [0.0001, 0.2])
    horizontal_detect_m: 0.012
    # released below this |x_c| (hysteresis; at most horizontal_detect_m)  (m, [0, 0.2])
    horizontal_release_m: 0.006
    # ticks below horizontal_release_m that confirm a release  (ticks, integer in [1, 200])
    horizontal_release_ticks: 6
    # key component 2 at detection: the stop position goes to the pattern generator at once; false: at release or landing
    replan_on_contact: true
    # ... but at least this far along the swing from the stance foot (negative: behind it)  (m, [-0.5, 0.5])
    replan_min_step_m: -0.05
    # F_z contact of eq. (23): a landing above this vertical force  (N, [1, 2000])
    vertical_detect_n: 60.0
    # loss of contact below this vertical force (hysteresis; at most vertical_detect_n)  (N, [0, 2000])
    vertical_release_n: 25.0
    # no state change of a detection axis faster than this  (ticks, integer in [0, 200])
    min_hold_ticks: 4
    # floor on eq. (16)'s shortened double support after an early contact  (s, [0, 2])
    min_next_double_support_s: 0.1
    # after a landing later than landing_time_tolerance_s the double support shrinks by twice the delay, to this  (s, [0, 2])
    min_late_double_support_s: 0.01
    # a late landing is forced after single support was extended this long  (s, [0, 2])
    max_extension_s: 0.25
    # eq. (16) after an early contact: T_ds + 2 (T_land - T_contact), the rolling time the text keeps; as_printed: 2 (T_land - T_contact)  (one of keep_rolling | as_printed)
    early_double_support: keep_rolling
    # eq. (16) after a late contact: T_ds - 2 (T_contact - T_land), floored; as_printed: T_ds  (one of shorten | as_printed)
    late_double_support: shorten
    # off the planned ground: a landing this far above or below the planned height ...  (m, [0, 0.5])
    landing_height_tolerance_m: 0.005
    # ... or this far off the planned time  (s, [0, 1])
    landing_time_tolerance_s: 0.03
  # the additions beyond the paper that act: all, none (the paper's method) or one (the paper's method plus it)  (one of all | none | release | clearance | landing | off_plan | ground_follow)
  additions: all
  release:  # addition: held feet, release deadline, retreat, release delay and capture
    # this group on; false: every release retargets by eq. (14), the landing keeps its time
    enabled: true
    # a release later than this before the planned landing is not acted on: the foot lands where it stopped  (s, [0, 5])
    min_time_to_landing_s: 0.3
    # from then on a foot still held retreats at once and lands in front of the obstacle; false: it waits
    retreat_at_deadline: true
    # a vertical contact while a held foot is above where it was stopped is not a landing (the obstacle's face holds the toe): the foot retreats and lands in front of it; false: it lands there
    retreat_on_held_contact: true
    # a foot not released lands this far behind where it touched  (m, [0, 0.2])
    retreat_m: 0.02
    # on a release the landing comes later by the time the foot was held, at most this (needs update_timing)  (s, [0, 1])
    delay_max_s: 0.1
    # ... and its target moves outward by this fraction of the lateral DCM drift the delay adds; 0: no shift  ([0, 2])
    capture_gain: 0.3
    # ... at most this far  (m, [0, 0.2])
    capture_max_m: 0.04
  clearance:  # addition: the swing clears the stance foot's height and remembered obstacles
    # this group on; false: every swing as planned, toward the plan's height
    enabled: true
    # a swing comes down to the mean height both feet stood at when it lifted off; false: the plan's height
    landing_height_from_feet: true
    # the apex clears the stance foot too, and a lower foot rises to it before moving forward; false: forward at once
    rise_to_stance_height: true
    # that rise only for a foot more than this below the stance foot  (m, [0, 0.1])
    rise_to_stance_margin_m: 0.003
    # after landing in front of an obstacle, the next swing rises to where it let go and its apex is this much higher (with swing_replan)  (m, [0, 0.2])
    obstacle_clearance_m: 0.02
  landing:  # addition: the landing phase after an off-plan landing, reaching down
    # this group on; false: no landing phase, no reaching down
    enabled: true
    # landing phase after a landing off the planned ground: the sole turns flat on its loaded rim this long  (s, [0, 2])
    compliance_s: 0.25
    # landing phase: a centre of pressure beyond this fraction of the sole turns it toward that edge  (fraction of the sole, [0, 1])
    flat_fraction: 0.7
    # ... at (excess x F_z) / this  (N m s/rad, [0.1, 100000])
    edge_damping_nms_rad: 10.0
    # ... at most this fast  (rad/s, [0, 20])
    edge_rate_limit_rad_s: 1.5
    # the angle found in the landing phase stays the sole's reference while it supports
    hold_angle: true
    # the landing phase turns the sole about the rim point it rests on; false: about its centre
    edge_pivot: true
    # a rim reference excuses a rim centre of pressure only while the desired ZMP is on this sole
    edge_reference_at_sole_only: true
    # a foot in its landing phase reaches down whatever its share of the weight
    settle_in_landing_phase: true
    # a supporting foot not touching the ground while it should carry weight reaches down this fast ...  (m/s, [0, 1])
    settle_speed_m_s: 0.03
    # ... when it is expected to carry more than this ...  (N, [0, 2000])
    settle_force_n: 100.0
    # ... and has not touched for this long  (s, [0, 2])
    settle_delay_s: 0.03
  off_plan:  # addition: softer stabilizer gains for a foot that landed off the plan
    # this group on; false: the stabilizer's gains for every foot
    enabled: true
    # foot damping D_R of a foot that landed off the plan, until its lift-off  (N m s/rad, [1, 100000] or inherit (= controller.stabilizer.damping_nms_rad))
    damping_nms_rad: 400.0
    # force difference D_z in a double support with such a foot  (N s/m, [10, 10000000] or inherit (= controller.stabilizer.force_difference_damping_ns_m))
    force_difference_damping_ns_m: 50000.0
    # such a foot's ground following out to this fraction of its sole  ((0, 1] or inherit (= controller.ground_follow.cop_fraction))
    ground_follow_cop_fraction: 0.7
    # ... and its lead beyond that fraction too (a sole pivoting on its rim turns without the body)
    lead_at_rim: true
    # a foot landed on the plan whose loaded sole tilts beyond this counts as off the plan; 0: off  (rad, [0, 0.5])
    tilt_rad: 0.015
    # ... when it tilts within this of its touch-down ...  (s, [0, 2])
    tilt_window_s: 0.3
    # ... with this foot damping D_R until its lift-off  (N m s/rad, [1, 100000] or inherit (= controller.off_plan.damping_nms_rad))
    tilted_damping_nms_rad: 200.0
  ground_follow:  # addition: a loaded stance sole follows the ground's orientation
    # this group on; false: the damping holds the angle found at landing
    enabled: true
    # a loaded stance sole's held angle moves toward its angle from IMU + encoders this fast; 0: off  (1/s, [0, 200])
    gain_1_s: 40.0
    # only on the difference beyond this  (rad, [0, 0.1])
    dead_band_rad: 0.003
    # the command also turns by this times the sole's own rotation while it tips away; 0: no lead  ([0, 5])
    lead: 1.0
    # while the sole carries this fraction of the robot's weight (also the tilt test's load)  (fraction of the weight, [0, 1])
    min_load: 0.3
    # while its centre of pressure is within this fraction of the sole's half length and width  (fraction of the sole, [0, 1])
    cop_fraction: 0.6
