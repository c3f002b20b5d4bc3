# Issue 29, phase map: controller.release.retreat_on_held_contact (a vertical contact while a held
# foot is above where it was stopped is not a landing: the foot retreats and lands in front of
# the obstacle) against landing there, on cases nobody looked at. On tuning cases
# (held_contact_retreat_tune.yaml, held_contact_retreat_phase_map.yaml) it changed only walks with
# a held foot; see docs/experiments.md.
# Rule, stated before the walk: the switch becomes the default when (a) on the tuning phase maps
# together (noise-free and noise seeds 4001-4005) it gains more than it loses with the two-sided
# exact McNemar p below 0.05, and on these fresh cases (b) it gains more phase-map walks than it
# loses, (c) over all cases it loses no more walks than it gains, (d) on each of fields, height
# maps and paper it loses no more than it gains or p is at least 0.05, and (e) the flat walks all
# walk. Otherwise it stays off (and goes, as item 4 asks).
#   biped sweep data/suites/held_contact_retreat_confirm.yaml --out runs/sweep/held_contact_retreat_confirm && biped sweep report runs/sweep/held_contact_retreat_confirm
name: held_contact_retreat_confirm
seeds:
  fields: [17001, 17200]
  height_maps: [17001, 17100]
  noise: [17001, 17040]
  phase_map_noise: [17001, 17003]
variants:
  - name: lands_there
  - name: retreats
    set: {controller.release.retreat_on_held_contact: true}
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
