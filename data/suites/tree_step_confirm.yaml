# Issue 32: the tree stepper's first version (sim.stepper: tree_step, dWorldStep's equations
# solved along the robot's tree, about twice as fast locked and six times full), which bounded
# friction by the final normal forces (today sim.contact.friction_bound: pyramid), against
# dWorldStep on cases nobody looked at, the rule stated before the walk. Where ODE's Dantzig
# solver leaves friction outside mu times the final normal force, it kept it inside
# (tests/sim/tree_stepper_test.cpp).
# Rule: tree_step becomes the default when, paired over all cases, it loses no more walks than
# it gains or the two-sided exact McNemar p is at least 0.05, and the same holds on each of the
# fields, the height maps, the paper cases and the phase map; the flat walks must all walk.
# Otherwise the default stays world_step.
# Walked at c0601c2: 455 against 461 of 510; 25 gained, 31 lost, p = 0.50 (fields 13 / 7, height
# maps 3 / 4, paper 3 / 13 with p = 0.021, phase map 6 / 7, flat 40 / 40 both): the paper cases
# lose, so the default stayed world_step. These seeds are tuning seeds now; the tree stepper then
# took dWorldStep's friction bound (data/suites/tree_step_ode_confirm.yaml).
#   biped sweep data/suites/tree_step_confirm.yaml --out runs/sweep/tree_step_confirm && biped sweep report runs/sweep/tree_step_confirm
name: tree_step_confirm
seeds:
  fields: [14001, 14200]
  height_maps: [14001, 14100]
  noise: [14001, 14040]
  phase_map_noise: [14001, 14001]
variants:
  - name: world_step
    set: {sim.stepper: world_step}
  - name: tree_step
    set: {sim.stepper: tree_step, sim.contact.friction_bound: pyramid}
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
