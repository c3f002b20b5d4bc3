# Robustness field 20, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 20 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_20
duration_s: 16.0
seed: 20
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0272, 0.0206, 0.023, 0.0271]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0078, 0.0191, 0.0271, 0.0262]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0172, 0.0051, 0.0123, 0.0298]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0031, 0.0096, 0.0285, 0.0135]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0063, 0.0095, 0.0273, 0.0101]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0128, 0.0188, 0.0242, 0.0148]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0024, 0.0172, 0.0011, 0.0028]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0057, 0.0208, 0.0085, 0.0207]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0049, 0.0035, 0.0007, 0.0212]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0258, 0.0066, 0.0071, 0.0004]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0193, 0.009, 0.0041, 0.0194]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.018, 0.0134, 0.0046, 0.0192]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0167, 0.013, 0.0049, 0.0279]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0259, 0.0207, 0.0299, 0.0174]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0103, 0.0035, 0.0182, 0.0156]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0131, 0.0298, 0.0252, 0.0034]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0265, 0.0001, 0.0195, 0.0095]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0219, 0.0286, 0.0159, 0.0229]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0016, 0.02, 0.0035, 0.0137]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.01, 0.0022, 0.0224, 0.0028]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0077, 0.0026, 0.0199, 0.009]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0013, 0.0008, 0.0066, 0.0152]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
