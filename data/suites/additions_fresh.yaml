# Issue 29, item 4: the additions that stayed, each switched off alone, paired with the method on
# the same cases (fresh when first walked, at 5c12a43; that run also had the six that showed
# nothing on tuning cases switched off together and one by one, before two of them were
# removed: docs/experiments.md): the terrain scenarios and step_up over fresh noise seeds, fresh
# random tile fields and height maps (sensor noise on, as by default).
#   biped sweep data/suites/additions_fresh.yaml --out runs/sweep/additions_fresh && biped sweep report runs/sweep/additions_fresh
name: additions_fresh
seeds:
  fresh: [8001, 8080]     # reported at the commit that added this suite
  noise: [8001, 8005]
variants:
  - name: method
  - name: no_lead_at_rim
    set: {controller.off_plan.lead_at_rim: false}
  - name: stiff_force_difference
    set: {controller.off_plan.force_difference_damping_ns_m: inherit}
  - name: no_ground_following
    set: {controller.ground_follow.gain_1_s: 0}
  - name: stance_damping_for_every_foot
    set: {controller.off_plan.damping_nms_rad: inherit, controller.off_plan.tilt_rad: 0}
  - name: centre_pivot
    set: {controller.landing.edge_pivot: false}
cases:
  - generator: scenarios
    name: terrain
    files: [../scenarios/late_contact.yaml, ../scenarios/side_slope.yaml, ../scenarios/folded_tile.yaml,
            ../scenarios/ramp_landing.yaml, ../scenarios/outward_tiles.yaml, ../scenarios/tile_rims.yaml,
            ../scenarios/random_tiles.yaml, ../scenarios/rim_pivot.yaml, ../scenarios/step_up.yaml]
    noise_seeds: noise
  - generator: random_tiles
    name: fresh_fields
    seeds: fresh
  - generator: random_tiles
    name: fresh_height_maps
    seeds: [8001, 8040]
    layout: height_map
