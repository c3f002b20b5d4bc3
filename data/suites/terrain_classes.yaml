# Which capability fails on which kind of terrain: one ramp or one folded tile under a landing,
# fields of flat steps or of gentle warps, and slopes under the whole walk; with the method,
# without the phase-dependent gains and without ground following.
#   biped sweep data/suites/terrain_classes.yaml --out runs/sweep/classes && biped sweep report runs/sweep/classes
name: terrain_classes
seeds:
  classes: [1, 8]
variants:
  - name: method
  - name: no_phase_gains
    set: {controller.reactive.phase_gains: false}
  - name: no_ground_following
    set: {controller.ground_follow.gain_1_s: 0}
cases:
  - generator: tile                 # a 0.26 m ramp under the left foot's first landing
    name: ramp
    shapes: [rising_forward, falling_forward, rising_left, rising_right]
    rises_m: [0.01, 0.02]
    positions: {left: [0.525, 0.105]}
    duration_s: 9
  - generator: tile                 # a folded tile under the left or the right foot's first landing
    name: fold
    shapes: [valley, ridge]
    rises_m: [0.01, 0.02, 0.03]
    positions: {left: [0.525, 0.105], right: [0.775, -0.105]}
    duration_s: 9
  - generator: random_tiles
    name: steps_1cm
    seeds: classes
    layout: flat_steps
    height_range_m: [0.0, 0.01]
  - generator: random_tiles
    name: steps_3cm
    seeds: classes
    layout: flat_steps
    height_range_m: [0.0, 0.03]
  - generator: random_tiles
    name: warped_1.5cm
    seeds: classes
    height_range_m: [0.0, 0.015]
  - generator: random_tiles
    name: random_3cm
    seeds: classes
  - generator: slope
    name: slope
    kinds: [sideways, hill]
    rises_m: [0.005, 0.01, 0.015]
