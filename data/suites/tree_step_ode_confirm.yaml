# Issue 32: the tree stepper (sim.stepper: tree_step) with dWorldStep's friction bound (each
# friction row bounded by mu times its normal force solved without friction, as ODE's Dantzig
# solver does; sim.contact.friction_bound: ode, the default) against dWorldStep on cases nobody
# looked at, the rule stated before the walk. The same equations and LCP solution as world_step,
# rounding apart (tests/sim/tree_stepper_test.cpp, simulation_test.cpp): standing 35x real time
# locked against 16x, 17x full against 2.5x.
# Rule: tree_step becomes the default when, paired over all cases, it loses no more walks than
# it gains or the two-sided exact McNemar p is at least 0.05, and the same holds on each of the
# fields, the height maps, the paper cases and the phase map; the flat walks must all walk.
# Otherwise the default stays world_step.
#   biped sweep data/suites/tree_step_ode_confirm.yaml --out runs/sweep/tree_step_ode_confirm && biped sweep report runs/sweep/tree_step_ode_confirm
name: tree_step_ode_confirm
seeds:
  fields: [15001, 15200]
  height_maps: [15001, 15100]
  noise: [15001, 15040]
  phase_map_noise: [15001, 15001]
variants:
  - name: world_step
    set: {sim.stepper: world_step}
  - name: tree_step
    set: {sim.stepper: tree_step}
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
