# Issue 29: the threshold of `controller.clearance.slid_off_m` (a foot lifting off more than this
# below where it touched down first rises obstacle_clearance_m above that height), on tuning
# cases only: the phase map without noise and with noise seed 4001, and random tile fields and
# height maps 3001-3100 (all looked at before). At 5 mm it helped the phase map and cost the
# fields: a sole that settles onto a tilted tile after touching it with a corner ends a few
# millimetres below its touch-down too (about the sole's half length times the tilt it turns
# through, under 10 mm on these tiles), while a sole sliding off a 1.5-3.5 cm block drops by
# about the block's height. Larger thresholds are walked here to find the one to confirm.
#   biped sweep data/suites/slid_off_tune.yaml --out runs/sweep/slid_off_tune && biped sweep report runs/sweep/slid_off_tune
name: slid_off_tune
seeds:
  noise: [4001, 4001]
  fields: [3001, 3100]
variants:
  - name: method
  - name: slid_off_10mm
    set: {controller.clearance.slid_off_m: 0.010}
  - name: slid_off_13mm
    set: {controller.clearance.slid_off_m: 0.013}
cases:
  - generator: phase_map
    foot: both
    swing: 2
    heights_m: [0.015, 0.02, 0.025, 0.03, 0.035]
    phases: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    noise_free: true
    noise_seeds: noise
  - generator: random_tiles
    name: fields
    seeds: fields
  - generator: random_tiles
    name: height_maps
    seeds: fields
    layout: height_map
