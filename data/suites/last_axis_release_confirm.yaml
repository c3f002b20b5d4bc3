# Issue 29, item 4 / paper_3cm: a foot held on both horizontal axes is released when its last
# held axis is (controller/reactive_swing.cpp): the first axis' release retargets that axis
# only, the landing is not delayed and the release deadline still applies to the axis that
# holds the foot. Before, a sideways release (the sole pressed against the block's face also
# trips y) delayed the landing by up to 0.1 s, moving the deadline past the forward axis'
# release: paper_3cm released in 4 of 20 tuning seeds (5001-5020), 0 of 20 with the change, and
# 403 of 420 tuning walks kept their command streams bit for bit (the rest: paired 0 gained,
# 1 lost, docs/experiments.md). This is a change of the code, not a switch: the suite is walked
# by the binary before it (da1128b) and by the one with it, into two folders, and compared.
# Rule, stated before the walk: the change stays when on these fresh cases (a) paper_3cm is not
# released in at least as many seeds as before, and (b) paired over all cases the new binary
# loses no more walks than it gains or the two-sided exact McNemar p is at least 0.05, the same
# on each of fields, height maps, paper and phase map, and flat walks all walk. Otherwise it is
# reverted.
#   biped sweep data/suites/last_axis_release_confirm.yaml --out runs/sweep/last_axis_release_confirm   (each binary)
#   biped sweep report runs/sweep/last_axis_release_confirm --compare runs/sweep/last_axis_release_confirm_before
name: last_axis_release_confirm
seeds:
  fields: [16001, 16200]
  height_maps: [16001, 16100]
  noise: [16001, 16040]
  phase_map_noise: [16001, 16001]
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
    noise_free: true
    noise_seeds: phase_map_noise
