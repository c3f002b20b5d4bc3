# Issue 27: the detection thresholds `biped tune thresholds` chooses between its two edges (the
# fastest within the false-detection bound, and the largest as fast on every contact measured
# there: their geometric mean), against the hand-tuned defaults, on cases nobody looked at,
# with the rule stated before the walk. Tuned from `biped tune record data/suites/tune_probe.yaml`
# at the commit adding this suite: horizontal_detect_m 9.8 mm (release 4.9 mm), vertical_detect_n
# 56 N (release 17 N); defaults 12 mm (6 mm), 60 N (25 N).
# Rule: "not worse" when, paired over all cases, the tuned values lose no more walks than they
# gain or the two-sided exact McNemar p is at least 0.05, and the same holds on each of the
# fields, the height maps and the phase map; the tuned values become the defaults only if they
# also gain more than they lose over all cases with p < 0.05. Also checked: no horizontal
# detection on the flat walks.
# Walked at a94645e: defaults 453 / 510, tuned 458 / 510; 18 lost, 23 gained, p = 0.53 (fields 9 / 8,
# height maps 2 / 2, paper 3 / 9, phase map 4 / 4, flat 0 / 0, no horizontal detection on flat): not
# worse by this rule, and not better: the defaults stay. These seeds are tuning seeds now.
#   biped tune record data/suites/tune_probe.yaml --out runs/tune_probe
#   biped tune thresholds runs/tune_probe/logs --out runs/tuned.yaml
#   biped tune validate runs/tuned.yaml data/suites/tune_thresholds_confirm.yaml --out runs/tune_thresholds_confirm
name: tune_thresholds_confirm
seeds:
  fields: [11001, 11200]
  height_maps: [11001, 11100]
  noise: [11001, 11040]
  phase_map_noise: [11001, 11001]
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
