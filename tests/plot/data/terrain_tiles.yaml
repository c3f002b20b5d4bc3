# A short walk over a few tiles, to exercise the terrain drawing of the plots (sole_xz,
# footprints, snapshots): a 2 cm block under the right foot's second landing, a sloped tile
# under the left foot, a 1 cm tile further on. The robot may stumble: fine for plotting.
name: terrain_tiles
duration_s: 8.0
seed: 1
robot:
  upper_body: locked
terrain:
  tiles:
    - center_xy_m: [0.80, -0.105]
      size_m: 0.30
      corner_heights_m: [0.02, 0.02, 0.02, 0.02]
    - center_xy_m: [1.05, 0.16]
      size_m: 0.30
      corner_heights_m: [0.0, 0.015, 0.015, 0.0]
    - center_xy_m: [1.60, 0.0]
      size_m: 0.40
      corner_heights_m: [0.01, 0.01, 0.01, 0.01]
walk:
  start_s: 1.0
  steps: 6
  step_lengths_m: [0.25, 0.25, 0.30]
  step_width_m: 0.19
  single_support_s: 0.7
  double_support_s: 0.2
  first_swing_foot: right
