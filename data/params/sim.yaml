# Simulator parameters, with their defaults. GENERATED from the declarations (the visit of
# each parameter struct, sim/sim_params.h) by
#   biped params --yaml sim > data/params/sim.yaml
# Edit the declarations and regenerate; tests/app/params_test.cpp checks that this file is
# what they give. Each key's comment: what it does (unit, allowed values). `biped params KEY`
# prints the same; docs/controller.md says how the parts work.
sim:
  # ODE step; the control period 0.005 s must be a whole multiple of it  (s, [0.0001, 0.005])
  physics_step_s: 0.001
  # tree_step (dWorldStep's equations and LCP solution, solved along the robot's tree; with the compliant foot world_step is used), world_step (dWorldStep, dense Dantzig LCP) or quick_step (iterative)  (one of world_step | tree_step | quick_step)
  stepper: tree_step
  # iterations when the stepper is quick_step  (integer in [1, 1000])
  quick_step_iterations: 50
  # magnitude of gravity, pointing -z  (m/s^2, [0, 100])
  gravity_m_s2: 9.81
  # gap between the lowest sole and the terrain at spawn  (m, [0, 0.1])
  spawn_clearance_m: 0.0
  # Gaussian noise on every sensor, seeded by the scenario seed (false: noise-free sensors, for tests)
  sensor_noise: true
  contact:  # ground contact
    # Coulomb friction (pyramid approximation, dContactApprox1)  ([0, 10])
    friction_mu: 1.0
    # contact spring per contact point (ERP and CFM from it and the damper)  (N/m, [1, 1000000000])
    stiffness_n_m: 1000000.0
    # contact damper per contact point  (N s/m, [0, 10000000])
    damping_ns_m: 2000.0
    # penetration allowed before correction  (m, [0, 0.01])
    surface_layer_m: 0.0005
    # cap on the penetration-correcting velocity  (m/s, [0.000001, 100])
    max_correcting_vel_m_s: 0.1
    # contact points kept per geom pair  (integer in [1, 64])
    max_contacts_per_pair: 8
    # ode: each friction row bounded by mu times its normal force solved without friction, as dWorldStep does (friction can end outside mu times the final normal force); pyramid: by the final normal force (needs sim.stepper = tree_step)  (one of ode | pyramid)
    friction_bound: ode
  servo:  # joint position servos
    # joint velocity command per rad of position error  (1/s, [0.001, 2000])
    position_gain_1_s: 200.0
    # multiplies the URDF effort limits  ([0.001, 10])
    effort_scale: 1.0
  noise:  # sensor noise, standard deviations when sensor_noise is true
    # joint encoders: standard deviation  (rad, [0, 1])
    encoder_rad: 0.00001
    # joint velocities: standard deviation  (rad/s, [0, 10])
    encoder_velocity_rad_s: 0.001
    # ankle force sensors: standard deviation per axis  (N, [0, 1000])
    force_n: 2.0
    # ankle torque sensors: standard deviation per axis  (N m, [0, 100])
    torque_nm: 0.2
    # IMU gyro: standard deviation per axis  (rad/s, [0, 10])
    gyro_rad_s: 0.002
    # IMU accelerometer: standard deviation per axis  (m/s^2, [0, 100])
    accel_m_s2: 0.02
  foot_compliance:  # HRP-2's shock absorber between the ankle sensor and the sole
    # a compliant element between the ankle sensor and the sole plate (false: a rigid foot)
    enabled: false
    # mass of the sole plate below the element (taken from the foot link's mass)  (kg, [0.01, 1])
    sole_plate_mass_kg: 0.4
    # the element's vertical spring, per foot  (N/m, [1000, 100000000])
    vertical_stiffness_n_m: 40000.0
    # its vertical damper  (N s/m, [0, 1000000])
    vertical_damping_ns_m: 600.0
    # its roll and pitch spring  (N m/rad, [10, 10000000])
    rotational_stiffness_nm_rad: 400.0
    # its roll and pitch damper  (N m s/rad, [0, 100000])
    rotational_damping_nms_rad: 10.0
