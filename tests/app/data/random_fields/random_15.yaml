# Robustness field 15, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 15 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_15
duration_s: 16.0
seed: 15
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.029, 0.0003, 0.0221, 0.0047]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0296, 0.0005, 0.0264, 0.0204]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0257, 0.03, 0.0072, 0.0101]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0212, 0.0084, 0.0079, 0.0069]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0257, 0.0262, 0.0239, 0.0067]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0277, 0.0153, 0.0069, 0.0137]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0126, 0.0024, 0.0169, 0.0108]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0171, 0.0279, 0.0194, 0.0122]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0259, 0.0299, 0.0147, 0.0284]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0006, 0.0042, 0.0052, 0.0281]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0207, 0.0216, 0.0086, 0.0148]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0266, 0.003, 0.0035, 0.0014]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0141, 0.0252, 0.0166, 0.012]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0151, 0.0054, 0.0284, 0.0106]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0071, 0.0093, 0.0247, 0.0095]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0271, 0.0101, 0.0132, 0.0022]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0272, 0.0239, 0.0142, 0.0035]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0148, 0.0113, 0.0252, 0.0278]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0222, 0.0086, 0.0012, 0.0268]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0283, 0.0048, 0.015, 0.0144]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0293, 0.0013, 0.0019, 0.0253]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0171, 0.0139, 0.0233, 0.0178]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
