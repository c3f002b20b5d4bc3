# A 2 cm platform under both feet from x = 0.4 m to the end of the walk. The left foot steps
# onto it late in its first swing, high enough; the right foot's next swing starts on the floor
# and crosses the platform's edge early, still low (as the paper's tile, but the stance foot
# stands on the platform). The controller is told nothing of this terrain.
name: step_up
duration_s: 16.0
seed: 1
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0200, 0.0200, 0.0200, 0.0200]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
