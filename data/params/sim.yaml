# Simulator parameters (sim/sim_params.h documents each key; the defaults there are these).
sim:
  physics_step_s: 0.001          # ODE step; 0.005 s must be a whole multiple of it
  stepper: world_step            # world_step (dWorldStep, Dantzig LCP) | quick_step
  quick_step_iterations: 50      # used when stepper = quick_step
  gravity_m_s2: 9.81
  spawn_clearance_m: 0.0         # gap between the lowest sole and the terrain at spawn
  sensor_noise: false            # Gaussian noise on every sensor (seeded by the scenario seed)
  contact:
    friction_mu: 1.0             # Coulomb friction, pyramid approximation
    stiffness_n_m: 1000000.0     # contact spring per contact point (ERP/CFM from kp, kd, h)
    damping_ns_m: 2000.0         # contact damper per contact point
    surface_layer_m: 0.0005      # penetration allowed before correction
    max_correcting_vel_m_s: 0.1  # cap on the penetration-correcting velocity
    max_contacts_per_pair: 8
  servo:
    position_gain_1_s: 200.0     # joint velocity command per rad of position error
    effort_scale: 1.0            # multiplies the URDF effort limits
  noise:                         # standard deviations when sensor_noise is true
    encoder_rad: 0.00001
    encoder_velocity_rad_s: 0.001
    force_n: 2.0
    torque_nm: 0.2
    gyro_rad_s: 0.002
    accel_m_s2: 0.02
