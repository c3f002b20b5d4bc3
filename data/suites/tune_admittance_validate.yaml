# Validation of the tuned swing admittance (issue 27, items 3 and 5), its rule stated before it was
# walked: paired with the current gains, two-sided exact McNemar at 0.05 over all cases; p < 0.05
# in the tuned gains' favour makes them the defaults, anything else keeps today's.
# First run (fields 9701-9900, noise 9701-9720, looked at now): the gains chosen without the foot's
# inertia in the model (M 0.193 kg, D_T 27.89, K_T 2057) fell on all 260 cases, flat ones too
# (current 245 / 260): the force estimate sees the foot's own acceleration a tick late, and a
# virtual mass that small makes that loop diverge. With the inertia fed back and the stability
# requirement, `biped tune admittance` on the probe walks of tune_probe.yaml (recorded at f3d768c)
# chooses M 1.0 kg, D_T 63.03 N s/m, K_T 500 N/m; this run: new fresh cases, random tile fields
# 9901-10100, the paper's blocks and flat walks with sensor noise 9741-9760. Walked at 148bdd5:
# current 252 / 260 (96.9 %, 94.0-98.4 %), tuned 244 / 260 (93.8 %, 90.2-96.2 %); 15 / 7
# discordant against the tuned gains, p = 0.134 (fields 14 / 6, paper 1 / 1, flat 0 / 0): not
# better, today's gains stay. These seeds are tuning seeds now.
#   biped tune record data/suites/tune_probe.yaml --out runs/tune_probe
#   biped tune admittance runs/tune_probe/logs --out runs/tuned_admittance.yaml --report runs/tune_admittance
#   biped tune validate runs/tuned_admittance.yaml data/suites/tune_admittance_validate.yaml --out runs/tune_admittance_validate
name: tune_admittance_validate
seeds:
  fresh: [9901, 10100]
  noise: [9741, 9760]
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
