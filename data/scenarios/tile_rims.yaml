# Another random tile field of the robustness study (scripts/reactive_results.py
# random_field(250): a tuning seed, not one of the issue's seeds 1-20), drawn like
# random_tiles.yaml: every tile its own four corner heights in 0-3 cm, steps of up to 3 cm
# between tiles. Its feet come down on tilted tiles and rims, off the plan: walked with the
# softer force difference control in a double support with such a foot
# (controller.off_plan.force_difference_damping_ns_m); with the stabilizer's stiff value
# in every double support the body leans forward with the stance soles and the robot falls
# forward after its last step. The controller is told nothing of this terrain.
name: tile_rims
duration_s: 16.0
seed: 250
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0116, 0.028, 0.0169, 0.002]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0012, 0.0072, 0.005, 0.0112]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0123, 0.0285, 0.0138, 0.0164]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0093, 0.0268, 0.0243, 0.0048]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0246, 0.0128, 0.0057, 0.0141]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0064, 0.0173, 0.0252, 0.0127]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0137, 0.0201, 0.0116, 0.0174]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0102, 0.0065, 0.028, 0.0137]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0276, 0.0225, 0.0107, 0.0232]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0074, 0.0248, 0.0255, 0.0239]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0154, 0.0258, 0.0271, 0.0071]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0142, 0.0171, 0.0151, 0.0237]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.008, 0.0156, 0.0058, 0.0276]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0171, 0.0112, 0.0227, 0.0073]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0222, 0.0021, 0.0037, 0.0045]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0269, 0.022, 0.0297, 0.0035]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0006, 0.0209, 0.0057, 0.0273]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0297, 0.0008, 0.0293, 0.0092]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0247, 0.0082, 0.0013, 0.027]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.004, 0.0241, 0.0277, 0.0116]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0191, 0.0237, 0.0012, 0.0109]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0011, 0.016, 0.0186, 0.0086]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
