# A sustained sideways slope: the ground falls 1 cm per 0.3 m to the right (-y), 1.9 deg, from
# x = 0.4 m to the end of the walk (faded in from the floor over the first two rows of tiles).
# Every sole lands and stands on a 1.9 deg roll (the feet 0.7 cm apart in height), within the
# landing tolerances, so no landing phase turns it: the body leans with the sole unless the
# stance ankle follows the ground (controller.ground_follow.gain_1_s).
# The controller is told nothing of this terrain.
name: side_slope
duration_s: 16.0
seed: 1
terrain:
  tiles:
    - center_xy_m: [0.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0000, 0.0050, 0.0000]
    - center_xy_m: [0.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0050, 0.0100, 0.0000]
    - center_xy_m: [0.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0000, 0.0100, 0.0050]
    - center_xy_m: [0.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0050, 0.0100, 0.0200, 0.0100]
    - center_xy_m: [1.15, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0000, 0.0100, 0.0100]
    - center_xy_m: [1.15, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0100, 0.0100, 0.0200, 0.0200]
    - center_xy_m: [1.45, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0000, 0.0100, 0.0100]
    - center_xy_m: [1.45, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0100, 0.0100, 0.0200, 0.0200]
    - center_xy_m: [1.75, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0000, 0.0100, 0.0100]
    - center_xy_m: [1.75, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0100, 0.0100, 0.0200, 0.0200]
    - center_xy_m: [2.05, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0000, 0.0100, 0.0100]
    - center_xy_m: [2.05, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0100, 0.0100, 0.0200, 0.0200]
    - center_xy_m: [2.35, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0000, 0.0100, 0.0100]
    - center_xy_m: [2.35, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0100, 0.0100, 0.0200, 0.0200]
    - center_xy_m: [2.65, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0000, 0.0100, 0.0100]
    - center_xy_m: [2.65, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0100, 0.0100, 0.0200, 0.0200]
    - center_xy_m: [2.95, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0000, 0.0100, 0.0100]
    - center_xy_m: [2.95, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0100, 0.0100, 0.0200, 0.0200]
    - center_xy_m: [3.25, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0000, 0.0100, 0.0100]
    - center_xy_m: [3.25, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0100, 0.0100, 0.0200, 0.0200]
    - center_xy_m: [3.55, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0000, 0.0100, 0.0100]
    - center_xy_m: [3.55, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0100, 0.0100, 0.0200, 0.0200]
    - center_xy_m: [3.85, -0.15]
      size_m: 0.30
      corner_heights_m: [0.0000, 0.0000, 0.0100, 0.0100]
    - center_xy_m: [3.85, 0.15]
      size_m: 0.30
      corner_heights_m: [0.0100, 0.0100, 0.0200, 0.0200]
walk:
  steps: 12
  step_lengths_m: [0.25, 0.25, 0.30]
