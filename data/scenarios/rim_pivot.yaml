# One of the random tile fields of the robustness study (scripts/reactive_results.py
# random_field(1028): a fresh seed, on which no default was chosen before this file): 11 rows of
# two 0.3 m tiles from x = 0.4 m to 3.7 m, every tile with its own four corner heights drawn in
# 0-3 cm. The right foot's 4th landing (x = 2.0 m) comes down on a warped tile (one corner 2.9 cm, the others
# under 0.6 cm); in its single support the sole rests on its outer rim and pivots there, and
# without the lead at the rim (controller.off_plan.lead_at_rim=false) the body rolls
# with it, the lateral COG runs toward the swinging foot and the robot falls over the left foot
# at 9.7 s. With it the ankle turns with the pivoting sole and every step is taken. The
# controller is told nothing of this terrain.
name: rim_pivot
duration_s: 16.0
seed: 1028
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0139, 0.0118, 0.0189, 0.0076]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0269, 0.014, 0.0164, 0.0255]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0007, 0.0034, 0.0232, 0.0195]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0279, 0.0262, 0.0279, 0.0172]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0023, 0.0032, 0.0094, 0.0268]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0017, 0.0052, 0.0183, 0.0068]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0158, 0.0219, 0.0249, 0.0037]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0115, 0.0158, 0.0035, 0.0053]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0137, 0.0081, 0.0224, 0.0224]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0294, 0.0044, 0.0082, 0.0144]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0055, 0.0016, 0.0291, 0.0033]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0006, 0.0031, 0.0217, 0.0061]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.008, 0.0091, 0.0144, 0.0275]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0023, 0.0074, 0.0134, 0.0038]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0093, 0.0105, 0.0219, 0.013]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0285, 0.0224, 0.0019, 0.0268]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0035, 0.0292, 0.0264, 0.0245]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0044, 0.0169, 0.0134, 0.0206]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0286, 0.0198, 0.0285, 0.0007]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0043, 0.0103, 0.027, 0.0094]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0043, 0.0263, 0.0246, 0.0072]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0274, 0.0138, 0.0278, 0.0066]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
