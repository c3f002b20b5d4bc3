# Robustness field 1, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 1 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_1
duration_s: 16.0
seed: 1
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.004, 0.0254, 0.0229, 0.0077]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0149, 0.0135, 0.0195, 0.0237]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0028, 0.0009, 0.0251, 0.013]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0229, 0.0001, 0.0134, 0.0216]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0069, 0.0284, 0.027, 0.0009]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0008, 0.0162, 0.0282, 0.0114]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0065, 0.0127, 0.0009, 0.0067]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0131, 0.0149, 0.007, 0.0069]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0066, 0.0138, 0.0087, 0.0006]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0251, 0.0167, 0.0193, 0.0056]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0298, 0.0258, 0.0036, 0.01]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0216, 0.0213, 0.0281, 0.0127]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0249, 0.0201, 0.0091, 0.0176]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0265, 0.0254, 0.0152, 0.0177]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.001, 0.0073, 0.0239, 0.0124]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0052, 0.0165, 0.0211, 0.0202]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0112, 0.0132, 0.0153, 0.0234]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0156, 0.0118, 0.0147, 0.0009]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0013, 0.0211, 0.0295, 0.0178]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0118, 0.0051, 0.0151, 0.0295]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0231, 0.0162, 0.0258, 0.007]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0154, 0.0286, 0.0173, 0.0138]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
