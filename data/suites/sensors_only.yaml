# Issue 29, item 1 (sensors only): what the controller loses when it reads the waist attitude
# from its own filter (gyro + accelerometer) instead of the simulator's truth, and with sensor
# noise on top, paired on the same tuning cases (random tile fields of the tuning range, the
# paper cases over tuning noise seeds).
#   biped sweep data/suites/sensors_only.yaml --out runs/sweep/sensors_only && biped sweep report runs/sweep/sensors_only
name: sensors_only
seeds:
  tuning: [101, 200]
  noise: [21, 40]
variants:
  - name: truth_attitude
  - name: filter
    set: {controller.attitude.ideal: false}
  - name: filter_noise
    set: {controller.attitude.ideal: false, sim.sensor_noise: true}
cases:
  - generator: random_tiles
    name: fields
    seeds: tuning
  - generator: scenarios
    name: paper
    files: [../scenarios/paper_2cm.yaml, ../scenarios/paper_3cm.yaml]
    noise_seeds: noise
