# Robustness field 2, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 2 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_2
duration_s: 16.0
seed: 2
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0287, 0.0284, 0.0017, 0.0025]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0251, 0.0221, 0.0201, 0.0092]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0182, 0.0182, 0.0174, 0.0048]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0129, 0.0118, 0.0217, 0.0298]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0285, 0.0163, 0.0133, 0.008]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0011, 0.0008, 0.0139, 0.0096]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0114, 0.0268, 0.0158, 0.0168]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0071, 0.0007, 0.0098, 0.0041]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0153, 0.03, 0.0202, 0.0055]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0268, 0.0239, 0.022, 0.0272]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0229, 0.0237, 0.0106, 0.0294]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0289, 0.0048, 0.0226, 0.0215]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0138, 0.0159, 0.0147, 0.0277]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.015, 0.0249, 0.0106, 0.0265]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.027, 0.0138, 0.017, 0.0276]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0217, 0.0146, 0.0067, 0.0097]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.021, 0.005, 0.0272, 0.008]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0273, 0.0093, 0.0287, 0.0212]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0151, 0.0155, 0.0195, 0.0176]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0094, 0.0062, 0.0154, 0.028]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0187, 0.0023, 0.0246, 0.0218]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0272, 0.0057, 0.0223, 0.0018]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
