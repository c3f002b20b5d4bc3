# Robustness field 12, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 12 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_12
duration_s: 16.0
seed: 12
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0142, 0.0197, 0.02, 0.0043]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0003, 0.0112, 0.0082, 0.0243]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0207, 0.018, 0.0167, 0.0198]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0044, 0.0132, 0.0049, 0.0272]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0018, 0.0246, 0.0022, 0.0206]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0101, 0.0121, 0.0253, 0.0006]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0018, 0.0275, 0.0153, 0.0027]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0296, 0.0284, 0.0034, 0.0127]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0041, 0.0094, 0.0186, 0.0049]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0209, 0.0015, 0.0051, 0.0245]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.012, 0.0126, 0.0179, 0.0143]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0115, 0.0009, 0.0218, 0.029]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0293, 0.0199, 0.0107, 0.0109]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0207, 0.0202, 0.0034, 0.007]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0109, 0.0153, 0.0243, 0.015]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0008, 0.0247, 0.0129, 0.0156]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0067, 0.0128, 0.0116, 0.0232]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0031, 0.0165, 0.0053, 0.0209]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0011, 0.0083, 0.0103, 0.0191]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0016, 0.0138, 0.0063, 0.0085]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0143, 0.0288, 0.0144, 0.0287]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.005, 0.0277, 0.0109, 0.0057]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
