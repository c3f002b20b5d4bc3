# A raised landing spot: the right foot's second landing (planned at x = 0.8 m) meets a 2.3 cm
# tile about 0.1 s before the planned landing time (Fig. 3's 0.6 s single support).
name: early_contact
duration_s: 10.0
seed: 1
robot:
  upper_body: locked
terrain:
  tiles:
    - center_xy_m: [0.825, -0.105]
      size_m: 0.26
      corner_heights_m: [0.023, 0.023, 0.023, 0.023]
walk:
  start_s: 1.0
  steps: 6
  step_lengths_m: [0.25, 0.25, 0.30]
  step_width_m: 0.19
  single_support_s: 0.7
  double_support_s: 0.2
  first_swing_foot: right
