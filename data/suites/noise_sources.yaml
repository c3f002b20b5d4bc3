# Issue 29: which sensor's noise costs the tile fields (noise on costs them a few points against
# noise-free sensors): each sensor's noise switched off alone, against all noise on, paired, on
# tuning cases (fields and height maps 101-200).
#   biped sweep data/suites/noise_sources.yaml --out runs/sweep/noise_sources && biped sweep report runs/sweep/noise_sources
name: noise_sources
seeds:
  tuning: [101, 200]
variants:
  - name: method
  - name: no_force_torque_noise
    set: {sim.noise.force_n: 0.0, sim.noise.torque_nm: 0.0}
  - name: no_imu_noise
    set: {sim.noise.gyro_rad_s: 0.0, sim.noise.accel_m_s2: 0.0}
  - name: no_encoder_noise
    set: {sim.noise.encoder_rad: 0.0, sim.noise.encoder_velocity_rad_s: 0.0}
  - name: noise_free
    set: {sim.sensor_noise: false}
cases:
  - generator: random_tiles
    name: fields
    seeds: tuning
  - generator: random_tiles
    name: height_maps
    seeds: tuning
    layout: height_map
