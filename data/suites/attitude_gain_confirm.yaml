# Issue 29: the attitude filter's accelerometer correction at 0.2 1/s (today 0.01) on cases nobody
# looked at, the rule stated before the walk. On tuning cases (data/suites/attitude_gain_tune.yaml:
# fields and height maps 101-200, paper_2cm / paper_3cm x noise 21-40) 0.2 walked 235 / 240
# against 224 / 240 (14 gained, 3 lost, p = 0.013); 0.05 walked 229, 1.0 fell on most (the walking
# accelerations then tilt the estimate).
# Rule: 0.2 becomes the default when, paired over all cases, it gains more walks than it loses
# with a two-sided exact McNemar p below 0.05, and on each of the fields, the height maps, the
# paper cases and the phase map it loses no more than it gains or p is at least 0.05; the flat
# walks must all walk. Otherwise the default stays 0.01.
# Walked at 29be94e: 455 against 455 of 510; 28 gained, 28 lost, p = 1 (fields 14 / 12,
# height maps 5 / 4, paper 3 / 6, phase map 6 / 6, flat 40 / 40 both): not confirmed, the default
# stays 0.01. These seeds are tuning seeds now.
#   biped sweep data/suites/attitude_gain_confirm.yaml --out runs/sweep/attitude_gain_confirm && biped sweep report runs/sweep/attitude_gain_confirm
name: attitude_gain_confirm
seeds:
  fields: [13001, 13200]
  height_maps: [13001, 13100]
  noise: [13001, 13040]
  phase_map_noise: [13001, 13001]
variants:
  - name: method
  - name: correction_0.2
    set: {controller.attitude.accel_correction_gain_1_s: 0.2}
cases:
  - generator: random_tiles
    name: fields
    seeds: fields
  - generator: random_tiles
    name: height_maps
    seeds: height_maps
    layout: height_map
  - generator: scenarios
    name: paper
    files: [../scenarios/paper_2cm.yaml, ../scenarios/paper_3cm.yaml]
    noise_seeds: noise
  - generator: scenarios
    name: flat
    files: [../scenarios/flat.yaml]
    noise_seeds: noise
  - generator: phase_map
    foot: both
    swing: 2
    heights_m: [0.015, 0.02, 0.025, 0.03, 0.035]
    phases: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    noise_free: false
    noise_seeds: phase_map_noise
