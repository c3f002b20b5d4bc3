# Robustness field 13, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 13 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_13
duration_s: 16.0
seed: 13
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0078, 0.0206, 0.0205, 0.0255]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0056, 0.0069, 0.0044, 0.0068]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.022, 0.0039, 0.0159, 0.0064]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0088, 0.0129, 0.0251, 0.0183]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0004, 0.0083, 0.0044, 0.0261]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0243, 0.0242, 0.0248, 0.0223]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0285, 0.0238, 0.0077, 0.0255]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0146, 0.0227, 0.0169, 0.0129]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0109, 0.0129, 0.0094, 0.0035]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0246, 0.0239, 0.0296, 0.0207]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0166, 0.0225, 0.004, 0.0203]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0133, 0.0053, 0.0061, 0.0157]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0076, 0.0138, 0.0182, 0.0119]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0039, 0.0147, 0.0071, 0.0071]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0058, 0.011, 0.0022, 0.0195]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0286, 0.0117, 0.0216, 0.028]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0013, 0.0043, 0.0242, 0.0251]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0192, 0.0048, 0.0124, 0.026]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0266, 0.0241, 0.0061, 0.0256]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0112, 0.0215, 0.0041, 0.0291]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0181, 0.0217, 0.0064, 0.0185]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0174, 0.0177, 0.0108, 0.0218]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
