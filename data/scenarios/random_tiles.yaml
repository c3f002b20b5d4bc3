# One of the random tile fields of the robustness study (scripts/reactive_results.py
# random_field(135): a tuning seed, not one of the issue's seeds 1-20): 11 rows of two 0.3 m
# tiles from x = 0.4 m to 3.7 m, every tile with its own four corner heights drawn in 0-3 cm, so
# that the soles land on tilted and warped tiles and across steps of up to 3 cm between tiles;
# the right foot's second swing hits the first row. Walked with the softer foot damping of a
# foot that landed off the plan (controller.off_plan.damping_nms_rad); with the stance
# value for every foot the robot falls at 5.9 s. The controller is told nothing of this terrain.
name: random_tiles
duration_s: 16.0
seed: 135
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0201, 0.0188, 0.0175, 0.0146]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0246, 0.0036, 0.0085, 0.0178]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0046, 0.0191, 0.0108, 0.0252]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0082, 0.0251, 0.028, 0.0084]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0077, 0.0009, 0.0085, 0.0076]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0157, 0.0294, 0.0089, 0.0216]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0107, 0.0103, 0.0069, 0.0253]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.029, 0.0067, 0.0215, 0.0215]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0208, 0.0117, 0.0035, 0.0216]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0142, 0.0127, 0.0238, 0.0048]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0072, 0.0091, 0.0297, 0.0145]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0158, 0.0239, 0.0099, 0.0024]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0086, 0.0024, 0.0221, 0.0244]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0121, 0.001, 0.0026, 0.0037]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0055, 0.0155, 0.0004, 0.0134]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0112, 0.0047, 0.0065, 0.0199]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0207, 0.0064, 0.0148, 0.0261]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0159, 0.0241, 0.0279, 0.0138]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0043, 0.0005, 0.0183, 0.0288]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0183, 0.0101, 0.0027, 0.0229]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0027, 0.0189, 0.0225, 0.0173]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0252, 0.0026, 0.0033, 0.0293]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
