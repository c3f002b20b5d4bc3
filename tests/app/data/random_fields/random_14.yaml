# Robustness field 14, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 14 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_14
duration_s: 16.0
seed: 14
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0032, 0.0211, 0.0196, 0.0282]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0081, 0.0077, 0.022, 0.0198]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0091, 0.0205, 0.0119, 0.0233]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0036, 0.0067, 0.027, 0.0107]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0078, 0.0241, 0.0189, 0.0045]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0165, 0.0199, 0.0049, 0.0196]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0037, 0.0101, 0.0025, 0.0061]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0293, 0.0121, 0.0297, 0.0132]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0182, 0.0262, 0.0206, 0.0033]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0177, 0.019, 0.0054, 0.0028]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0262, 0.0154, 0.0058, 0.0136]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0065, 0.0239, 0.015, 0.0031]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0245, 0.0027, 0.0084, 0.0008]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0222, 0.0034, 0.0158, 0.0028]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0144, 0.0206, 0.016, 0.0137]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0145, 0.0131, 0.0179, 0.0028]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0142, 0.0071, 0.026, 0.0282]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.002, 0.0043, 0.0211, 0.0171]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0006, 0.0211, 0.0283, 0.0127]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0104, 0.0171, 0.0282, 0.0079]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0091, 0.0057, 0.0189, 0.0141]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0077, 0.0116, 0.001, 0.0094]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
