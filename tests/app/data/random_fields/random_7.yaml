# Robustness field 7, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 7 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_7
duration_s: 16.0
seed: 7
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0097, 0.0045, 0.0195, 0.0022]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0161, 0.011, 0.0017, 0.0152]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0011, 0.013, 0.0021, 0.0027]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0127, 0.0248, 0.0037, 0.0067]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0188, 0.0284, 0.0173, 0.0119]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0293, 0.0014, 0.0258, 0.0087]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0043, 0.0035, 0.0093, 0.0245]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0054, 0.0174, 0.0192, 0.0112]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0164, 0.0019, 0.0018, 0.0062]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0204, 0.0128, 0.0094, 0.0176]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0136, 0.009, 0.0238, 0.021]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0073, 0.0172, 0.0158, 0.0263]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0219, 0.0086, 0.0294, 0.0035]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0125, 0.0227, 0.0046, 0.0147]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0012, 0.02, 0.0229, 0.0172]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0263, 0.0094, 0.0209, 0.0178]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0174, 0.0137, 0.0252, 0.0283]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0142, 0.0199, 0.0018, 0.021]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0194, 0.0298, 0.0247, 0.0085]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0116, 0.0201, 0.0007, 0.0139]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.005, 0.0035, 0.0018, 0.023]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0039, 0.0074, 0.0117, 0.0261]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
