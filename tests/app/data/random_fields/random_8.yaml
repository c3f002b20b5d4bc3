# Robustness field 8, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 8 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_8
duration_s: 16.0
seed: 8
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0068, 0.0289, 0.0038, 0.0211]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0026, 0.0074, 0.03, 0.0063]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0193, 0.0138, 0.0136, 0.0148]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0058, 0.0249, 0.0027, 0.007]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0006, 0.008, 0.0122, 0.0271]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0114, 0.0034, 0.0078, 0.0297]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0019, 0.0186, 0.0113, 0.0198]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0102, 0.0207, 0.0149, 0.0195]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.027, 0.0174, 0.0043, 0.0019]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0284, 0.0147, 0.0058, 0.0284]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0174, 0.0219, 0.0264, 0.0086]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0107, 0.0263, 0.004, 0.0229]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0029, 0.0207, 0.0211, 0.0285]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0253, 0.0151, 0.0059, 0.0045]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0159, 0.0153, 0.0021, 0.0271]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0152, 0.021, 0.0066, 0.0073]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0004, 0.0103, 0.008, 0.0127]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0113, 0.025, 0.0267, 0.0053]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0119, 0.005, 0.0199, 0.0292]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0061, 0.023, 0.009, 0.0004]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0229, 0.0103, 0.0051, 0.0131]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.007, 0.0123, 0.0134, 0.0125]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
