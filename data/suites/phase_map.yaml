# The collision phase map (the paper's future work: a collision at any phase of single support):
# one block of 1.5-3.5 cm on each foot's path, met by that foot's second swing at 0.1-0.9 of its
# single support, without sensor noise and with noise on fresh seeds.
#   biped sweep data/suites/phase_map.yaml --out runs/sweep/phase_map && biped sweep report runs/sweep/phase_map
name: phase_map
seeds:
  fresh: [4001, 4003]
variants:
  - name: method
cases:
  - generator: phase_map
    foot: both
    swing: 2
    heights_m: [0.015, 0.02, 0.025, 0.03, 0.035]
    phases: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    noise_free: true
    noise_seeds: fresh
