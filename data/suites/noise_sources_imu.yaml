# Issue 29: of the IMU's noise (which costs the tuning fields, data/suites/noise_sources.yaml), the
# gyro's and the accelerometer's each switched off alone, against all noise on, paired, on the
# same tuning cases (fields and height maps 101-200).
#   biped sweep data/suites/noise_sources_imu.yaml --out runs/sweep/noise_sources_imu && biped sweep report runs/sweep/noise_sources_imu
name: noise_sources_imu
seeds:
  tuning: [101, 200]
variants:
  - name: method
  - name: no_gyro_noise
    set: {sim.noise.gyro_rad_s: 0.0}
  - name: no_accel_noise
    set: {sim.noise.accel_m_s2: 0.0}
cases:
  - generator: random_tiles
    name: fields
    seeds: tuning
  - generator: random_tiles
    name: height_maps
    seeds: tuning
    layout: height_map
