# Fixture for scenario_test: every section, a relative URDF next to this file.
name: tiles fixture
duration_s: 6.5
seed: 7
robot:
  urdf: model.urdf
  upper_body: full
terrain:
  tiles:
    - center_xy_m: [0.55, -0.095]
      size_m: 0.30
      corner_heights_m: [0.02, 0.02, 0.02, 0.02]
    - center_xy_m: [1.0, 0.0]
      size_m: 0.5
      corner_heights_m: [0.0, 0.05, 0.05, 0.0]
walk:
  start_s: 0.5
  steps: 4
  step_lengths_m: [0.1, 0.2]
  step_width_m: 0.2
  single_support_s: 0.8
  double_support_s: 0.1
  first_swing_foot: left
params:
  sim.sensor_noise: true
  controller:
    stabilizer: {zmp_gains: [1, 2, 3]}
  label: "yes"
