# Walk 10 steps on flat ground: 0.25, 0.25, then 0.30 m per step (issue 3's flat walk).
# The walk takes 1.0 s of standing + 10 x (0.7 + 0.2) s = 10 s, plus the final double
# support; the remaining time lets the robot come to rest.
name: flat
duration_s: 14.0
seed: 1
robot:
  upper_body: locked   # locked | full
walk:
  start_s: 1.0
  steps: 10
  step_lengths_m: [0.25, 0.25, 0.30]
  step_width_m: 0.19
  single_support_s: 0.7
  double_support_s: 0.2
  first_swing_foot: right
