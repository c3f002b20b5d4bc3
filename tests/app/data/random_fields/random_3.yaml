# Robustness field 3, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 3 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_3
duration_s: 16.0
seed: 3
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0071, 0.0163, 0.0111, 0.0181]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0188, 0.002, 0.0004, 0.0251]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0078, 0.007, 0.0299, 0.0141]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0251, 0.0143, 0.0192, 0.0045]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.019, 0.026, 0.0157, 0.0222]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0201, 0.0019, 0.0227, 0.0177]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.009, 0.0009, 0.026, 0.0142]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0216, 0.0264, 0.0214, 0.0276]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0118, 0.024, 0.0133, 0.0281]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0264, 0.0029, 0.0041, 0.0065]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.029, 0.0131, 0.0188, 0.009]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0152, 0.0116, 0.0105, 0.0176]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0175, 0.0271, 0.0205, 0.0279]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0257, 0.0297, 0.0201, 0.0049]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0258, 0.0289, 0.0271, 0.0171]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0214, 0.0063, 0.0249, 0.0172]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0085, 0.0019, 0.0256, 0.0297]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0027, 0.024, 0.0123, 0.0045]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0088, 0.0231, 0.0262, 0.0013]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0184, 0.0013, 0.0216, 0.0099]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0264, 0.0294, 0.0152, 0.03]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0093, 0.0023, 0.018, 0.0009]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
