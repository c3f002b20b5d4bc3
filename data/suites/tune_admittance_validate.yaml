# Validation of the tuned swing admittance (issue 27, items 3 and 5), its rule stated before it was
# walked: `biped tune admittance` on the probe walks of tune_probe.yaml (tuning seeds, recorded at
# f3d768c) chose M 0.193 kg, D_T 27.89 N s/m, K_T 2057 N/m against today's 1.5 / 150 / 1500. Here, cases nobody
# walked before (random tile fields 9701-9900, the paper's blocks and flat walks with sensor noise
# 9701-9720), walked with the current and the tuned gains, paired, two-sided exact McNemar at 0.05
# over all cases: p < 0.05 in the tuned gains' favour makes them the defaults; anything else keeps
# today's.
#   biped tune record data/suites/tune_probe.yaml --out runs/tune_probe
#   biped tune admittance runs/tune_probe/logs --out runs/tuned_admittance.yaml --report runs/tune_admittance
#   biped tune validate runs/tuned_admittance.yaml data/suites/tune_admittance_validate.yaml --out runs/tune_admittance_validate
name: tune_admittance_validate
seeds:
  fresh: [9701, 9900]
  noise: [9701, 9720]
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
