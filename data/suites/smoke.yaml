# A few cases of each generator, two variants: checks that the sweep machinery and the method work
# (under a minute on two cores): biped sweep data/suites/smoke.yaml
name: smoke
seeds:
  tuning: [1, 2]
variants:
  - name: method
  - name: no_swing_replan
    set: {controller.reactive.swing_replan: false}
cases:
  - generator: scenarios
    name: paper
    files: [../scenarios/flat.yaml, ../scenarios/paper_2cm.yaml]
  - generator: random_tiles
    name: fields
    seeds: tuning
  - generator: phase_map
    foot: right
    heights_m: [0.02]
    phases: [0.2, 0.6]
