# Issue 29: the attitude filter's accelerometer correction rate on tuning cases. The filter is
# levelled from the first accelerometer sample (its noise, 0.02 m/s^2 per axis, tilts it by about
# 0.1 deg) and corrected at 0.01 1/s, so that first error stays for the whole walk; the IMU's noise
# is what costs the tuning fields (data/suites/noise_sources.yaml). Faster corrections let the
# first error decay within the walk, at the cost of more of the walking accelerations in the tilt.
#   biped sweep data/suites/attitude_gain_tune.yaml --out runs/sweep/attitude_gain_tune && biped sweep report runs/sweep/attitude_gain_tune
name: attitude_gain_tune
seeds:
  tuning: [101, 200]
  noise: [21, 40]
variants:
  - name: method
  - name: correction_0.05
    set: {controller.attitude.accel_correction_gain_1_s: 0.05}
  - name: correction_0.2
    set: {controller.attitude.accel_correction_gain_1_s: 0.2}
  - name: correction_1
    set: {controller.attitude.accel_correction_gain_1_s: 1.0}
cases:
  - generator: random_tiles
    name: fields
    seeds: tuning
  - generator: random_tiles
    name: height_maps
    seeds: tuning
    layout: height_map
  - generator: scenarios
    name: paper
    files: [../scenarios/paper_2cm.yaml, ../scenarios/paper_3cm.yaml]
    noise_seeds: noise
