# Issue 29, item 4: the two additions that helped alone with sensor noise on tuning cases (the
# lead at the rim, p = 0.0072; the softer off-plan force difference, p = 0.027; on the
# additions_fresh cases, since looked at), each switched off alone against the method on fresh
# cases (fresh when first walked, at the commit that added this suite): the terrain scenarios and
# step_up over fresh noise seeds, fresh random tile fields and height maps, sensor noise on.
#   biped sweep data/suites/additions_confirm.yaml --out runs/sweep/additions_confirm && biped sweep report runs/sweep/additions_confirm
name: additions_confirm
seeds:
  fresh: [8301, 8400]
  noise: [8301, 8305]
variants:
  - name: method
  - name: no_lead_at_rim
    set: {controller.off_plan.lead_at_rim: false}
  - name: stiff_force_difference
    set: {controller.off_plan.force_difference_damping_ns_m: inherit}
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
    seeds: [8301, 8360]
    layout: height_map
