# Robustness field 18, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 18 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_18
duration_s: 16.0
seed: 18
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0054, 0.0198, 0.01, 0.0059]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0147, 0.0148, 0.0144, 0.0137]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0079, 0.0076, 0.0208, 0.0097]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0202, 0.0236, 0.026, 0.0283]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.007, 0.0071, 0.022, 0.0173]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0061, 0.0203, 0.0262, 0.0251]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0065, 0.009, 0.0002, 0.0293]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0066, 0.0218, 0.0161, 0.0178]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0158, 0.0248, 0.018, 0.0091]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0034, 0.0143, 0.0277, 0.0044]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0205, 0.0189, 0.0048, 0.0062]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0206, 0.0131, 0.0122, 0.0144]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.003, 0.0211, 0.0177, 0.016]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0102, 0.0243, 0.0247, 0.0163]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0027, 0.0044, 0.0046, 0.0024]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0194, 0.0163, 0.0061, 0.0273]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0189, 0.0238, 0.0245, 0.0204]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0158, 0.0295, 0.004, 0.0207]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0265, 0.0144, 0.0245, 0.0054]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0125, 0.0081, 0.0119, 0.0211]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0043, 0.0102, 0.0254, 0.009]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0038, 0.0298, 0.0162, 0.0005]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
