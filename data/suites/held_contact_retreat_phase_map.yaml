# The phase map part of held_contact_retreat_tune.yaml on four more tuning noise seeds (the
# switch acts only on held feet; the fields, height maps and paper cases there kept 406 of 420
# command streams and no outcome changed).
#   biped sweep data/suites/held_contact_retreat_phase_map.yaml --out runs/sweep/held_contact_retreat_phase_map && biped sweep report runs/sweep/held_contact_retreat_phase_map
name: held_contact_retreat_phase_map
seeds:
  phase_map_noise: [4002, 4005]
variants:
  - name: lands_there
  - name: retreats
    set: {controller.release.retreat_on_held_contact: true}
cases:
  - generator: phase_map
    foot: both
    swing: 2
    heights_m: [0.015, 0.02, 0.025, 0.03, 0.035]
    phases: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    noise_free: false
    noise_seeds: phase_map_noise
