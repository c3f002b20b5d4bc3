# Another random tile field of the robustness study (scripts/reactive_results.py
# random_field(293): a tuning seed, not one of the issue's seeds 1-20), drawn like
# random_tiles.yaml: every tile its own four corner heights in 0-3 cm. Its stance soles come
# to lie on tiles that fall away outward, the body leaning with them and the centre of pressure
# 60-100 % out: walked with the wider ground following of a foot that landed off the plan
# (controller.off_plan.ground_follow_cop_fraction 0.7); with the stabilizer's 0.6 for
# every foot the robot falls after its last step. The controller is told nothing of this terrain.
name: outward_tiles
duration_s: 16.0
seed: 293
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0143, 0.0034, 0.015, 0.0123]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0132, 0.0183, 0.0233, 0.0223]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0062, 0.0241, 0.0066, 0.0147]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0191, 0.0214, 0.0152, 0.0013]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0228, 0.0051, 0.0129, 0.008]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.01, 0.0246, 0.0208, 0.0297]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0043, 0.0174, 0.0219, 0.025]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0233, 0.0056, 0.0206, 0.0105]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0185, 0.0135, 0.0082, 0.0071]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.014, 0.0022, 0.0296, 0.0006]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0083, 0.0299, 0.0194, 0.0168]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0021, 0.0075, 0.0215, 0.0114]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0223, 0.0061, 0.0106, 0.0031]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.017, 0.0074, 0.0188, 0.0215]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0254, 0.0288, 0.0132, 0.0067]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0079, 0.0247, 0.0058, 0.0094]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0141, 0.0016, 0.0139, 0.0192]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0198, 0.0286, 0.0168, 0.0262]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0077, 0.0083, 0.0083, 0.024]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0043, 0.0061, 0.0042, 0.0043]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0238, 0.0176, 0.0072, 0.0059]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0087, 0.0264, 0.0061, 0.0195]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
