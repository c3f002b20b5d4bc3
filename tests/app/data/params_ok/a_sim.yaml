sim:
  physics_step_s: 0.001
  sensor_noise: false
  stepper: world_step
  quick_step_iterations: 50
  tiny: 1e-9
  contact: {friction_mu: 1.0, stiffness_n_m: 1.0e6}
