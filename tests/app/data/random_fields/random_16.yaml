# Robustness field 16, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 16 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_16
duration_s: 16.0
seed: 16
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0108, 0.0144, 0.0125, 0.0134]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0123, 0.0197, 0.0078, 0.019]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0003, 0.0091, 0.0101, 0.0043]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0223, 0.0093, 0.0237, 0.0287]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0076, 0.0268, 0.0242, 0.02]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0008, 0.0137, 0.0188, 0.0089]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0067, 0.0093, 0.0077, 0.0236]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0104, 0.0127, 0.0193, 0.0285]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0088, 0.0013, 0.0292, 0.025]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0237, 0.0157, 0.007, 0.0046]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0091, 0.0138, 0.002, 0.021]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0218, 0.0004, 0.0253, 0.0147]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0276, 0.0143, 0.0239, 0.0136]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0184, 0.015, 0.0007, 0.0043]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.007, 0.0122, 0.0111, 0.0162]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0198, 0.012, 0.0096, 0.0153]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0286, 0.0235, 0.0197, 0.0245]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0068, 0.003, 0.0028, 0.0036]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0003, 0.0188, 0.0276, 0.0034]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0206, 0.0282, 0.023, 0.0046]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0192, 0.0077, 0.0053, 0.0003]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0158, 0.0276, 0.0031, 0.0044]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
