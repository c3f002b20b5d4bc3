# A lowered landing spot: the robot walks on a 2.5 cm platform with a hole (0.6 m long) where the
# right foot's second landing is planned (x = 0.8 m); the foot keeps descending at constant speed and lands
# about 0.1 s after the planned time (Fig. 3's 0.8 s single support).
name: late_contact
duration_s: 10.0
seed: 1
robot:
  upper_body: locked
terrain:
  tiles:
    - center_xy_m: [-0.10, -0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [-0.10, 0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [0.20, -0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [0.20, 0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [0.50, -0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [0.50, 0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [0.80, 0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [1.10, 0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [1.40, -0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [1.40, 0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [1.70, -0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [1.70, 0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [2.00, -0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [2.00, 0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [2.30, -0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [2.30, 0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [2.60, -0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [2.60, 0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [2.90, -0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [2.90, 0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [3.20, -0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
    - center_xy_m: [3.20, 0.15]
      size_m: 0.30
      corner_heights_m: [0.025, 0.025, 0.025, 0.025]
walk:
  start_s: 1.0
  steps: 6
  step_lengths_m: [0.25, 0.25, 0.30]
  step_width_m: 0.19
  single_support_s: 0.7
  double_support_s: 0.2
  first_swing_foot: right
