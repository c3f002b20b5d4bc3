# Issue 27: the swing admittance `biped tune admittance` now chooses (of the gains meeting its
# requirements that detect every probe collision on the fastest gains' tick or sooner, the one
# with the least free-swing deviation) against the hand-tuned defaults, on cases nobody looked
# at, with the rule stated before the walk. Tuned from `biped tune record data/suites/tune_probe.yaml`
# at the commit adding this suite: swing_mass_kg 0.858, swing_damping_ns_m 119.5,
# swing_stiffness_n_m 1585 (defaults 1.5, 150, 1500; the fastest gains, tried before: 1.0, 63, 500).
# Rule: "not worse" when, paired over all cases, the tuned gains lose no more walks than they
# gain or the two-sided exact McNemar p is at least 0.05, and the same holds on each of the
# fields, the height maps and the phase map; the tuned gains become the defaults only if they
# also gain more than they lose over all cases with p < 0.05. Also checked: no horizontal
# detection on the flat walks.
# Walked at 7eb1ef1: defaults 452 / 510, tuned 459 / 510; 23 lost, 30 gained, p = 0.41 (fields 7 / 15,
# height maps 3 / 5, paper 6 / 7, phase map 7 / 3, flat 0 / 0, no horizontal detection on flat): not
# worse by this rule, and not better: the defaults stay. paper_3cm is released in 35 of 40 with the
# tuned gains (14 of 40 with the defaults). These seeds are tuning seeds now.
#   biped tune record data/suites/tune_probe.yaml --out runs/tune_probe
#   biped tune admittance runs/tune_probe/logs --out runs/tuned_admittance.yaml
#   biped tune validate runs/tuned_admittance.yaml data/suites/tune_admittance_confirm.yaml --out runs/tune_admittance_confirm
name: tune_admittance_confirm
seeds:
  fields: [12001, 12200]
  height_maps: [12001, 12100]
  noise: [12001, 12040]
  phase_map_noise: [12001, 12001]
variants:
  - name: method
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
