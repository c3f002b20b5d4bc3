# An unseen folded tile under one landing: a 0.26 m tile whose (-x,-y)-(+x,+y) diagonal lies on
# the floor while its other two corners are 2 cm high (a valley), where the left foot's second
# landing is planned (x = 0.525 m). No plane fits it: the flat sole comes to rest on two opposite
# corners, a line through its centre, and on that line it tips as the body moves over it. Ground
# following drives the tipping sole on down onto the tile instead of letting it carry the body.
# The controller is told nothing of this terrain.
name: folded_tile
duration_s: 9.0
seed: 1
terrain:
  tiles:
    - center_xy_m: [0.525, 0.105]
      size_m: 0.26
      corner_heights_m: [0.0, 0.02, 0.0, 0.02]
walk:
  start_s: 1.0
  steps: 5
  step_lengths_m: [0.25, 0.25, 0.30]
  step_width_m: 0.19
  single_support_s: 0.7
  double_support_s: 0.2
  first_swing_foot: right
