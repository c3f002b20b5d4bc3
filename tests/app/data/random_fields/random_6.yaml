# Robustness field 6, as the retired results script wrote it (every tile its own four corner
# heights in 0-3 cm, 11 rows of two 0.3 m tiles, a 12-step walk): the sweep's random_tiles
# generator draws the same field for seed 6 (tests/sweep/terrain_gen_test.cpp checks it).
name: random_6
duration_s: 16.0
seed: 6
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0238, 0.0247, 0.0146, 0.0078]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0, 0.0199, 0.0141, 0.0228]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0112, 0.0231, 0.0082, 0.0241]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0219, 0.0124, 0.0161, 0.0205]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0058, 0.0166, 0.0242, 0.008]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0241, 0.0206, 0.0253, 0.0101]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0028, 0.024, 0.0241, 0.0134]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0028, 0.0059, 0.019, 0.0087]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0285, 0.0177, 0.006, 0.0197]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0108, 0.028, 0.0273, 0.0154]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0193, 0.0209, 0.0242, 0.0293]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0009, 0.0108, 0.0181, 0.0091]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0177, 0.0027, 0.0264, 0.0158]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0035, 0.0199, 0.0094, 0.0059]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0145, 0.0041, 0.0063, 0.026]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0209, 0.0004, 0.0233, 0.0005]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.01, 0.0271, 0.0186, 0.0092]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0113, 0.0117, 0.0038, 0.03]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0016, 0.0127, 0.0224, 0.0119]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0294, 0.0074, 0.0294, 0.0268]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0201, 0.0267, 0.0134, 0.0249]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0239, 0.0155, 0.0141, 0.0212]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
