# Probe walks for `biped tune thresholds` (issue 27): the paper's scenarios with sensor noise, random
# tile fields and collision phase-map cells, on tuning seeds only (101-300) so that fresh seeds stay
# for checking what the tuning suggests.
#   biped tune record data/suites/tune_probe.yaml --out runs/tune_probe && biped tune thresholds runs/tune_probe/logs
name: tune_probe
seeds:
  tuning: [101, 103]
  fields: [101, 104]
variants:
  - name: method
cases:
  - generator: scenarios
    name: paper
    files: [../scenarios/paper_2cm.yaml, ../scenarios/paper_3cm.yaml, ../scenarios/early_contact.yaml,
            ../scenarios/late_contact.yaml, ../scenarios/flat.yaml]
    noise_seeds: tuning
  - generator: random_tiles
    name: fields
    seeds: fields
  - generator: phase_map
    foot: right
    swing: 2
    heights_m: [0.02, 0.03]
    phases: [0.2, 0.5, 0.8]
    noise_seeds: tuning
