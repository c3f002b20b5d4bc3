# Issue 29, item 4, on fresh cases: the six additions that showed nothing on tuning cases
# (data/suites/terrain_adaptation.yaml: the lead at the rim, the off-plan ground-following
# fraction, the ZMP inward offset, the softer off-plan force difference control, the rise-wait
# limit, the IK clamp) switched off together, and each of the three that helped there (ground
# following, the off-plan stance damping, the edge pivot) switched off alone, paired with the
# method on the same fresh cases: the terrain scenarios and step_up over fresh noise seeds, fresh
# random tile fields and height maps (sensor noise on, as by default).
#   biped sweep data/suites/additions_fresh.yaml --out runs/sweep/additions_fresh && biped sweep report runs/sweep/additions_fresh
name: additions_fresh
seeds:
  fresh: [8001, 8080]     # reported at the commit that added this suite
  noise: [8001, 8005]
variants:
  - name: method
  - name: without_the_six
    set: {controller.off_plan.lead_at_rim: false, controller.off_plan.ground_follow_cop_fraction: inherit,
          controller.zmp_inward_offset_m: 0, controller.off_plan.force_difference_damping_ns_m: inherit,
          controller.clearance.rise_wait_max_extension: 1, controller.ik_clamp_to_limits: false}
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
