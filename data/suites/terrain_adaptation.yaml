# The additions beyond the paper that adapt the controller to unseen terrain (two that changed no
# walk were removed: docs/experiments.md), each switched off alone at today's defaults, paired with the method on the same cases: the terrain scenarios they
# were found on, with sensor noise, and tuning fields. (The closed-loop tests once pinned such
# contrasts to single seeds and to the settings of the time they were found; they are measured
# here instead.)
#   biped sweep data/suites/terrain_adaptation.yaml --out runs/sweep/adaptation && biped sweep report runs/sweep/adaptation
name: terrain_adaptation
seeds:
  noise: [21, 25]         # looked at while these additions were found
  tuning: [101, 140]
variants:
  - name: method
  - name: no_ground_following
    set: {controller.ground_follow.gain_1_s: 0}
  - name: no_off_plan_ground_follow       # the stabilizer's 0.6 of the sole for every foot
    set: {controller.off_plan.ground_follow_cop_fraction: inherit}
  - name: zmp_under_ankle
    set: {controller.zmp_inward_offset_m: 0}
  - name: no_lead_at_rim
    set: {controller.off_plan.lead_at_rim: false}
  - name: stiff_force_difference          # the stabilizer's force difference control in every double support
    set: {controller.off_plan.force_difference_damping_ns_m: inherit}
  - name: stance_damping_for_every_foot
    set: {controller.off_plan.damping_nms_rad: inherit, controller.off_plan.tilt_rad: 0}
  - name: centre_pivot                    # a landing sole turned about its centre, not where it rests
    set: {controller.landing.edge_pivot: false}
cases:
  - generator: scenarios
    name: terrain
    files: [../scenarios/late_contact.yaml, ../scenarios/side_slope.yaml, ../scenarios/folded_tile.yaml,
            ../scenarios/ramp_landing.yaml, ../scenarios/outward_tiles.yaml, ../scenarios/tile_rims.yaml,
            ../scenarios/random_tiles.yaml, ../scenarios/rim_pivot.yaml]
    noise_seeds: noise
  - generator: random_tiles
    name: tuning_fields
    seeds: tuning
