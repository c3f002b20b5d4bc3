# Robustness field 5, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 5 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_5
duration_s: 16.0
seed: 5
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0187, 0.0223, 0.0239, 0.0283]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0222, 0.0277, 0.0009, 0.014]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0283, 0.0195, 0.027, 0.0034]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0141, 0.0074, 0.0163, 0.0172]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0004, 0.0065, 0.0084, 0.0275]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.023, 0.0048, 0.0239, 0.0042]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0185, 0.0038, 0.0001, 0.0261]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0063, 0.0065, 0.0295, 0.0262]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0087, 0.0288, 0.0162, 0.0203]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0061, 0.0282, 0.0207, 0.029]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0268, 0.009, 0.0108, 0.005]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0044, 0.002, 0.009, 0.0181]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0001, 0.0203, 0.0101, 0.0093]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0246, 0.0144, 0.0095, 0.0144]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0211, 0.0017, 0.0293, 0.0007]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0225, 0.0253, 0.0005, 0.0236]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.011, 0.0174, 0.0003, 0.0014]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0054, 0.0287, 0.0059, 0.0227]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0279, 0.0283, 0.0103, 0.0106]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0157, 0.0233, 0.0032, 0.0225]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0239, 0.0258, 0.0011, 0.0284]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0027, 0.0102, 0.0183, 0.0275]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
