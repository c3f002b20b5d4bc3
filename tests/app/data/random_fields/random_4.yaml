# Robustness field 4, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 4 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_4
duration_s: 16.0
seed: 4
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0071, 0.0031, 0.0119, 0.0046]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.002, 0.012, 0.0275, 0.024]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.023, 0.0067, 0.0161, 0.0083]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0052, 0.0032, 0.0064, 0.0278]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0249, 0.0242, 0.024, 0.0058]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0093, 0.0188, 0.022, 0.0256]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0264, 0.0026, 0.0182, 0.0202]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0152, 0.0053, 0.0142, 0.0027]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.028, 0.026, 0.0164, 0.009]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0273, 0.0172, 0.0265, 0.0254]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0153, 0.0124, 0.018, 0.0129]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0048, 0.0092, 0.0244, 0.0013]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0014, 0.0188, 0.0084, 0.016]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0141, 0.0103, 0.0299, 0.0059]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0124, 0.0061, 0.019, 0.0083]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0107, 0.0224, 0.0096, 0.0168]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0271, 0.003, 0.0018, 0.0069]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.023, 0.0185, 0.0071, 0.0099]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0053, 0.0138, 0.0013, 0.0209]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0269, 0.0286, 0.022, 0.0288]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0005, 0.0087, 0.029, 0.0233]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0123, 0.0283, 0.0186, 0.0245]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
