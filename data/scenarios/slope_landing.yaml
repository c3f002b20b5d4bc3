# An unseen slope under one landing: a 0.26 m ramp rising 1 cm toward the robot's left (2.2 deg
# of roll) where the left foot's second landing is planned (x = 0.525 m). The flat sole first
# touches the ramp with its outer edge; in the landing phase it turns flat on the ramp before it
# takes the weight, instead of tipping the whole robot by the slope. The controller is told
# nothing of this terrain.
name: slope_landing
duration_s: 9.0
seed: 1
robot:
  upper_body: locked
terrain:
  tiles:
    - center_xy_m: [0.525, 0.105]
      size_m: 0.26
      corner_heights_m: [0.0, 0.0, 0.01, 0.01]
walk:
  start_s: 1.0
  steps: 5
  step_lengths_m: [0.25, 0.25, 0.30]
  step_width_m: 0.19
  single_support_s: 0.7
  double_support_s: 0.2
  first_swing_foot: right
