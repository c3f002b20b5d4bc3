# A longer walk over a full field of tiles like the paper's Fig. 8: a 2 cm first block, then
# continuous tiles with corner heights between 0 and 2.5 cm (slopes up to about 2 deg) in each
# foot's lane. The controller knows nothing of it.
name: rough
duration_s: 16.0
seed: 1
robot:
  upper_body: locked
terrain:
  tiles:
    - center_xy_m: [0.550, -0.150]
      size_m: 0.30
      corner_heights_m: [0.020, 0.020, 0.020, 0.020]
    - center_xy_m: [0.850, -0.150]
      size_m: 0.30
      corner_heights_m: [0.020, 0.025, 0.020, 0.020]
    - center_xy_m: [0.850, 0.150]
      size_m: 0.30
      corner_heights_m: [0.000, 0.010, 0.010, 0.000]
    - center_xy_m: [1.150, -0.150]
      size_m: 0.30
      corner_heights_m: [0.025, 0.020, 0.025, 0.020]
    - center_xy_m: [1.150, 0.150]
      size_m: 0.30
      corner_heights_m: [0.010, 0.015, 0.020, 0.010]
    - center_xy_m: [1.450, -0.150]
      size_m: 0.30
      corner_heights_m: [0.020, 0.015, 0.020, 0.025]
    - center_xy_m: [1.450, 0.150]
      size_m: 0.30
      corner_heights_m: [0.015, 0.020, 0.025, 0.020]
    - center_xy_m: [1.750, -0.150]
      size_m: 0.30
      corner_heights_m: [0.015, 0.010, 0.010, 0.020]
    - center_xy_m: [1.750, 0.150]
      size_m: 0.30
      corner_heights_m: [0.020, 0.020, 0.020, 0.025]
    - center_xy_m: [2.050, -0.150]
      size_m: 0.30
      corner_heights_m: [0.010, 0.015, 0.010, 0.010]
    - center_xy_m: [2.050, 0.150]
      size_m: 0.30
      corner_heights_m: [0.020, 0.015, 0.015, 0.020]
    - center_xy_m: [2.350, -0.150]
      size_m: 0.30
      corner_heights_m: [0.015, 0.010, 0.005, 0.010]
    - center_xy_m: [2.350, 0.150]
      size_m: 0.30
      corner_heights_m: [0.015, 0.010, 0.010, 0.015]
    - center_xy_m: [2.650, -0.150]
      size_m: 0.30
      corner_heights_m: [0.010, 0.005, 0.005, 0.005]
    - center_xy_m: [2.650, 0.150]
      size_m: 0.30
      corner_heights_m: [0.010, 0.005, 0.005, 0.010]
    - center_xy_m: [2.950, -0.150]
      size_m: 0.30
      corner_heights_m: [0.005, 0.000, 0.000, 0.005]
    - center_xy_m: [2.950, 0.150]
      size_m: 0.30
      corner_heights_m: [0.005, 0.000, 0.000, 0.005]
walk:
  start_s: 1.0
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
  step_width_m: 0.19
  single_support_s: 0.7
  double_support_s: 0.2
  first_swing_foot: right
