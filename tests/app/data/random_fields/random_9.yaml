# Robustness field 9, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 9 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_9
duration_s: 16.0
seed: 9
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0139, 0.0112, 0.0042, 0.026]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0002, 0.0151, 0.0269, 0.0024]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0166, 0.0185, 0.0012, 0.0114]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0211, 0.0136, 0.0218, 0.0047]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0071, 0.0033, 0.0152, 0.0277]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0177, 0.0232, 0.0115, 0.0224]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0031, 0.0087, 0.0202, 0.0218]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0127, 0.0026, 0.008, 0.0063]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0084, 0.0243, 0.006, 0.0266]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0264, 0.0016, 0.0114, 0.0148]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0007, 0.0127, 0.0272, 0.0034]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0179, 0.0036, 0.0174, 0.0269]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0061, 0.0002, 0.0025, 0.0162]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0005, 0.0025, 0.0149, 0.0276]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0126, 0.0119, 0.0192, 0.0028]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0174, 0.0052, 0.0183, 0.0287]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0016, 0.0167, 0.0182, 0.0045]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.008, 0.0298, 0.0299, 0.0036]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0212, 0.0285, 0.0071, 0.0183]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0013, 0.011, 0.0202, 0.0177]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0232, 0.0026, 0.0104, 0.0259]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0175, 0.0135, 0.0121, 0.0296]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
