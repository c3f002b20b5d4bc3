# Robustness field 19, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 19 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_19
duration_s: 16.0
seed: 19
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0203, 0.0235, 0.0156, 0.0153]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0118, 0.0299, 0.0087, 0.0044]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0078, 0.0078, 0.0098, 0.008]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0032, 0.0098, 0.0093, 0.0171]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.006, 0.0021, 0.0061, 0.0163]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0117, 0.022, 0.0241, 0.0124]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.003, 0.0218, 0.0227, 0.0119]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0197, 0.009, 0.0274, 0.025]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0238, 0.0286, 0.007, 0.0164]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0219, 0.024, 0.0117, 0.0042]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0188, 0.0031, 0.0212, 0.0002]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0136, 0.0144, 0.0036, 0.0144]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.015, 0.0111, 0.0269, 0.026]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0267, 0.0073, 0.0008, 0.0113]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0034, 0.0212, 0.0079, 0.0039]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0085, 0.0121, 0.0221, 0.0138]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.009, 0.0203, 0.0014, 0.0063]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0206, 0.0226, 0.003, 0.002]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0152, 0.0197, 0.0005, 0.0131]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0082, 0.0026, 0.0051, 0.0086]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.014, 0.0034, 0.0186, 0.0264]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0205, 0.002, 0.0195, 0.019]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
