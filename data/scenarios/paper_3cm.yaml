# After the paper's Section V: steps 0.25, 0.25, then 0.3 m, walking cycle 0.9 s (single support
# 0.7 s, double 0.2 s). The first terrain is a 3 cm block placed so that the right foot's second
# swing hits its edge early in single support (its toe starts 1.7 cm in front of it). Beyond it
# the floor is flat: the sloped field of Fig. 8 is data/scenarios/rough.yaml. The controller is
# told nothing of this terrain.
name: paper_3cm
duration_s: 14.0
seed: 1
robot:
  upper_body: locked
terrain:
  tiles:
    - center_xy_m: [0.525, -0.13]
      size_m: 0.25
      corner_heights_m: [0.03, 0.03, 0.03, 0.03]
walk:
  start_s: 1.0
  steps: 10
  step_lengths_m: [0.25, 0.25, 0.30]
  step_width_m: 0.19
  single_support_s: 0.7
  double_support_s: 0.2
  first_swing_foot: right
