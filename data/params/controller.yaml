# Walking controller parameters (controller/walking_params.h, pattern_generator.h and
# swing_trajectory.h document each key; the defaults there are these).
controller:
  com_height_m: 0.79             # COG height above the stance soles while walking
  com_settle_s: 0.5              # time to bring the COG from its initial height
  first_shift_s: 0.6             # first double support (weight onto the stance foot)
  final_shift_s: 0.8             # last double support (back onto both feet)
  lookahead_steps: 4             # single supports planned ahead; the COG comes to rest after them
  zmp_forward_offset_m: 0.01     # planned ZMP ahead of the ankle
  support_margin_m: 0.01         # support polygon shrunk by this from the sole edges
  pattern:
    feedback_fast_pole_per_s: 50.0   # feedback poles {-w, -w, -this}
  swing:
    swing_height_m: 0.05
    descent_speed_m_s: 0.25
    constant_descent_s: 0.06
    lift_fraction: 0.5
    horizontal_end_before_landing_s: 0.05
    stop_time_s: 0.05
    release_speed_limit_m_s: 0.5
    late_descent_limit_m: 0.05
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
