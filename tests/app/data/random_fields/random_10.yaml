# Robustness field 10, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 10 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_10
duration_s: 16.0
seed: 10
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0171, 0.0129, 0.0173, 0.0062]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0244, 0.0247, 0.0196, 0.0048]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0156, 0.0098, 0.0075, 0.0286]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0299, 0.0013, 0.0258, 0.0181]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0114, 0.0085, 0.0202, 0.0137]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0206, 0.0199, 0.004, 0.023]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0295, 0.0291, 0.0184, 0.0013]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0001, 0.004, 0.0282, 0.0091]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.011, 0.0269, 0.0094, 0.0165]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0131, 0.0019, 0.0175, 0.0253]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0047, 0.0067, 0.0124, 0.0011]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0149, 0.0245, 0.0197, 0.016]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0257, 0.0045, 0.017, 0.0112]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.018, 0.0034, 0.0233, 0.0029]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.005, 0.0242, 0.0284, 0.013]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0124, 0.0074, 0.0082, 0.0185]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0054, 0.0036, 0.0137, 0.0049]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0195, 0.0246, 0.0233, 0.0144]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0104, 0.013, 0.0002, 0.0214]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0099, 0.0096, 0.0024, 0.0134]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0175, 0.0117, 0.0261, 0.0202]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0072, 0.0158, 0.0273, 0.0156]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
