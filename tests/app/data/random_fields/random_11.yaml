# Robustness field 11, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 11 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_11
duration_s: 16.0
seed: 11
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0136, 0.0168, 0.0277, 0.014]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0152, 0.0176, 0.0055, 0.0154]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0189, 0.0238, 0.0028, 0.0091]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0027, 0.0243, 0.0208, 0.0013]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0295, 0.0289, 0.0196, 0.0185]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0047, 0.0005, 0.0159, 0.0018]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0057, 0.0073, 0.0009, 0.0139]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0132, 0.0253, 0.0156, 0.0192]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.015, 0.0199, 0.0137, 0.0083]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0299, 0.0299, 0.0252, 0.0212]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0095, 0.0069, 0.0087, 0.0021]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.023, 0.012, 0.0254, 0.0116]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0287, 0.0254, 0.0, 0.0063]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0273, 0.0141, 0.0294, 0.0119]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0022, 0.0189, 0.0234, 0.0081]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0026, 0.01, 0.0289, 0.0227]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0035, 0.0074, 0.003, 0.0018]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0239, 0.0053, 0.0168, 0.0134]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0057, 0.022, 0.0039, 0.0193]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0035, 0.0126, 0.0064, 0.0081]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0291, 0.0241, 0.0091, 0.0265]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0063, 0.0118, 0.0256, 0.0193]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
