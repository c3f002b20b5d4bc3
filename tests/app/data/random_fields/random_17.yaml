# Robustness field 17, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 17 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_17
duration_s: 16.0
seed: 17
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0157, 0.0242, 0.0288, 0.0087]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.023, 0.0211, 0.0198, 0.0033]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0008, 0.0115, 0.0224, 0.0076]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.015, 0.0095, 0.0254, 0.0284]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.012, 0.03, 0.0019, 0.0244]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0263, 0.0045, 0.0212, 0.0168]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0287, 0.0063, 0.0162, 0.0265]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0192, 0.0093, 0.0025, 0.0282]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0142, 0.0299, 0.0042, 0.0244]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0244, 0.0276, 0.0005, 0.0112]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0016, 0.0226, 0.0106, 0.0288]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0112, 0.0232, 0.026, 0.0072]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0167, 0.0287, 0.0158, 0.0108]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.008, 0.0236, 0.0058, 0.0181]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0167, 0.0166, 0.0039, 0.0198]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0275, 0.0096, 0.01, 0.0273]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0174, 0.0082, 0.0003, 0.0226]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0104, 0.014, 0.0082, 0.019]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0219, 0.0093, 0.0023, 0.0296]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0273, 0.0006, 0.0169, 0.0206]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0121, 0.0219, 0.0288, 0.0177]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0117, 0.0059, 0.0075, 0.0045]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
