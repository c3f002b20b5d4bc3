# Validation of tuned detection thresholds (issue 27): cases nobody tuned on, walked by
# `biped tune validate TUNED.yaml data/suites/tune_validate.yaml --out DIR` with the current and
# the tuned values, paired: random tile fields, the paper's blocks with sensor noise, and flat
# walks with sensor noise (where any detection is a false one).
#   biped tune record data/suites/tune_probe.yaml --out runs/tune_probe
#   biped tune thresholds runs/tune_probe/logs --out runs/tuned.yaml --report runs/tune_report
#   biped tune validate runs/tuned.yaml data/suites/tune_validate.yaml --out runs/tune_validate
name: tune_validate
seeds:
  # 7001-7100 and noise 7001-7040 were reported at the commit that added this suite (the first
  # tuning, 1.1 mm): looked at since; these are the next fresh ranges.
  fresh: [7101, 7200]
  noise: [7041, 7080]
variants:
  - name: method
cases:
  - generator: random_tiles
    name: fields
    seeds: fresh
  - generator: scenarios
    name: paper
    files: [../scenarios/paper_2cm.yaml, ../scenarios/paper_3cm.yaml]
    noise_seeds: noise
  - generator: scenarios
    name: flat
    files: [../scenarios/flat.yaml]
    noise_seeds: noise
