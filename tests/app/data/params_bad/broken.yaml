sim:
  physics_step_s: 0.001
  list: [1, 2
  other: 3
