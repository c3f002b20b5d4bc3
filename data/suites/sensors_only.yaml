# Issue 29, item 1 (sensors only): the controller reads only its sensors (the waist attitude from
# its own filter on the gyro and accelerometer); what the sensor noise (on by default) costs
# against noise-free sensors, paired on the same tuning cases (random tile fields of the tuning
# range, the paper cases over tuning noise seeds, whose cases have noise in both variants).
#   biped sweep data/suites/sensors_only.yaml --out runs/sweep/sensors_only && biped sweep report runs/sweep/sensors_only
name: sensors_only
seeds:
  tuning: [101, 200]
  noise: [21, 40]
variants:
  - name: method
  - name: noise_free
    set: {sim.sensor_noise: false}
cases:
  - generator: random_tiles
    name: fields
    seeds: tuning
  - generator: scenarios
    name: paper
    files: [../scenarios/paper_2cm.yaml, ../scenarios/paper_3cm.yaml]
    noise_seeds: noise
