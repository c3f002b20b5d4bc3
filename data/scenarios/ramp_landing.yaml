# A steeper unseen slope under one landing: a 0.26 m ramp rising 2 cm forward (4.4 deg of pitch)
# where the left foot's second landing is planned (x = 0.525 m). The flat sole comes down on its
# toe, bounces, and rests on its toe when it takes the weight; in the landing phase it turns flat
# on the ramp about its toe (the rim point it rests on), so that the toe stays on the ground while
# the heel comes down. The controller is told nothing of this terrain.
name: ramp_landing
duration_s: 9.0
seed: 1
robot:
  upper_body: locked
terrain:
  tiles:
    - center_xy_m: [0.525, 0.105]
      size_m: 0.26
      corner_heights_m: [0.0, 0.02, 0.02, 0.0]
walk:
  start_s: 1.0
  steps: 5
  step_lengths_m: [0.25, 0.25, 0.30]
  step_width_m: 0.19
  single_support_s: 0.7
  double_support_s: 0.2
  first_swing_foot: right
