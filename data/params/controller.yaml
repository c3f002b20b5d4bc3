# Walking controller parameters (controller/walking_params.h, pattern_generator.h and
# swing_trajectory.h document each key; the defaults there are these).
controller:
  com_height_m: 0.79             # COG height above the stance soles while walking
  com_settle_s: 0.5              # time to bring the COG from its initial height
  ground_height_time_constant_s: 0.2  # the COG follows a change of stance height this slowly
  first_shift_s: 0.6             # first double support (weight onto the stance foot)
  final_shift_s: 0.8             # last double support (back onto both feet)
  measured_state_at_landing: true  # at each landing the pattern's reference COG is put on the measured one
  measured_state_gain: 1.0         # ... by this fraction of the difference ...
  measured_state_band_m: 0.003     # ... beyond this dead band on the position ...
  measured_state_band_m_s: 0.0    # ... and this one on the velocity
  lookahead_steps: 4             # single supports planned ahead; the COG comes to rest after them
  zmp_forward_offset_m: 0.01     # planned ZMP ahead of the ankle
  zmp_inward_offset_m: 0.005     # ... and this far from it toward the other foot (fewer falls on the tile fields, README)
  support_margin_m: 0.01         # support polygon shrunk by this from the sole edges
  ik_clamp_to_limits: true       # the inverse kinematics keeps the leg joints within their limits (a stretched leg: knee straight)
  pattern:
    feedback_fast_pole_per_s: 50.0   # feedback poles {-w, -w, -this}
  swing:
    swing_height_m: 0.035
    descent_speed_m_s: 0.25
    constant_descent_s: 0.06
    lift_fraction: 0.5
    horizontal_end_before_landing_s: 0.05
    stop_time_s: 0.05
    release_speed_limit_m_s: 2.0
    late_descent_limit_m: 0.05
  rolling:                           # foot rolling (eqs. (6)-(7)), + = toe down
    toe_off_pitch_rad: 0.0           # the rear foot up on its toe at lift-off
    heel_strike_pitch_rad: 0.0       # the foot lands on its heel, toe up
  attitude:                          # waist attitude for the estimate (controller/attitude_estimator.h)
    ideal: true                      # the sensor frame's ideal attitude (the simulator's truth); false: the filter
    accel_correction_gain_1_s: 0.01  # filter: the accelerometer pulls the gyro-integrated tilt back this fast ...
    accel_gate_m_s2: 1.5             # ... while its magnitude is within this of g
  stabilizer:
    enabled: true
    cog_position_gain: 1.41          # p_d = p_ref + gain (x - x_ref) + ...
    cog_velocity_gain_s: 0.40        # ... + gain (x' - x'_ref)
    cog_velocity_filter_hz: 20.0
    max_zmp_correction_m: 0.05
    damping_nms_rad: 1000.0          # foot damping D_R (eq. (18))
    damping_time_constant_s: 1.5
    damping_limit_rad: 0.17
    damping_min_force_n: 40.0
    force_difference_damping_ns_m: 200000.0
    force_difference_time_constant_s: 1.0
    force_difference_limit_m: 0.03
    posture_gain_1_s: 0.5
    posture_time_constant_s: 1.0
    posture_limit_rad: 0.1
    ground_follow_gain_1_s: 40.0     # a loaded stance sole resting around its centre of pressure turns the ankle toward its angle from IMU + encoders this fast ...
    ground_follow_dead_band_rad: 0.003  # ... on what lies beyond this from the held angle ...
    ground_follow_lead: 1.0          # ... and besides by this times the sole's own rotation per tick (a tipping sole is driven onto the ground) ...
    ground_follow_min_load: 0.3      # ... while it carries this fraction of the weight ...
    ground_follow_cop_fraction: 0.6  # ... and its centre of pressure is inside this fraction of the sole
  reactive:                          # the paper's reactive swing-foot control (Sections III-IV)
    phase_gains: true                # ablation switch: phase-dependent foot admittance
    swing_replan: true               # ablation switch: stop on collision, retarget on release
    update_timing: true              # ablation switch: end / extend single support on contact
    swing_mass_kg: 1.5               # swing foot admittance (x, y): M, D_T, K_T, K_f of eq. (17)
    swing_damping_ns_m: 150.0
    swing_stiffness_n_m: 1500.0
    swing_force_gain: 1.0
    landing_vertical_force_gain: 1.0 # swing foot z compliance while it comes down
    max_displacement_m: 0.04
    horizontal_detect_m: 0.012       # x_contact of eq. (22)
    horizontal_release_m: 0.006      # released below this (hysteresis)
    horizontal_release_ticks: 6
    release_min_time_to_landing_s: 0.3  # a later release is not acted on: the foot lands where it stopped
    retreat_at_release_deadline: true  # from then on a foot still held retreats at once (no wait for a release)
    landing_height_from_feet: true     # a swing comes down to the mean height of both feet, not the plan's
    rise_to_stance_height: true      # the swing's apex clears the stance foot too, and a lower foot rises to it before moving forward ...
    rise_to_stance_margin_m: 0.003   # ... when it starts more than this below it ...
    rise_wait_max_extension: 0.95    # ... but moves forward at once when its leg is this stretched (hip-ankle distance / reach)
    release_delay_max_s: 0.1         # on release the landing comes later by the time held, at most this
    release_capture_gain: 0.3        # ... and the landing target moves outward by this fraction of the lateral DCM drift that delay adds ...
    release_capture_max_m: 0.04      # ... at most this
    replan_on_contact: true          # the stop position goes to the pattern generator at detection ...
    replan_min_step_m: -0.05         # ... but never more than this behind the stance foot
    retreat_m: 0.02                  # ... this far behind where it touched
    obstacle_clearance_m: 0.02       # its next swing first rises to where the obstacle let go, apex this higher
    vertical_detect_n: 60.0          # F_z contact of eq. (23)
    vertical_release_n: 25.0
    min_hold_ticks: 4
    min_next_double_support_s: 0.1   # floor on eq. (16)
    min_late_double_support_s: 0.01  # after a landing over 30 ms late (landing_time_tolerance_s) the double support shrinks by twice the delay, to this
    max_extension_s: 0.25            # a late landing is forced after this extension
    landing_compliance_s: 0.25       # landing phase (off the planned ground): edge damping from a light load on
    landing_flat_fraction: 0.7       # ... a COP beyond this fraction of the sole turns it flat ...
    landing_edge_damping_nms_rad: 10.0  # ... this softly ...
    landing_edge_rate_limit_rad_s: 1.5  # ... and at most this fast
    landing_hold_angle: true         # ... and the sole angle found is kept while the foot supports
    landing_edge_pivot: true         # ... turning about the rim point it rests on, not about its centre
    landing_edge_reference_at_sole_only: true  # ... a rim reference excuses a rim centre of pressure only when the desired ZMP is on this sole
    landing_settle_in_landing_phase: true  # a foot in its landing phase reaches down whatever its share of the weight
    landing_height_tolerance_m: 0.005  # off the planned ground: this far off the planned height ...
    landing_time_tolerance_s: 0.03   # ... or this far off the planned time
    landing_settle_speed_m_s: 0.03   # a supporting foot not touching the ground reaches down this fast ...
    landing_settle_force_n: 100.0    # ... when it is expected to carry more than this ...
    landing_settle_delay_s: 0.03     # ... and has not touched for this long
    off_plan_damping_nms_rad: 400.0  # foot damping D_R of a foot that landed off the plan, until its lift-off (0: damping_nms_rad)
    off_plan_force_difference_damping_ns_m: 50000.0  # force difference D_z in a double support with such a foot (0: the stabilizer's)
    off_plan_ground_follow_cop_fraction: 0.7  # such a foot's ground following out to this fraction of its sole (0: the stabilizer's)
    off_plan_lead_at_rim: true       # ... and its lead beyond that fraction too (a sole pivoting on its rim turns without the body)
    off_plan_tilt_rad: 0.015         # a foot landed on the plan whose loaded sole tilts beyond this ...
    off_plan_tilt_window_s: 0.3      # ... within this of its touch-down counts as off the plan ...
    tilted_damping_nms_rad: 200.0    # ... with this foot damping until its lift-off (0: off_plan_damping_nms_rad)
