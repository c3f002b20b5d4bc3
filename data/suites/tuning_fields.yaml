# The random tile fields that defaults are chosen on (fields.yaml's tuning range), with the method
# and the stance damping for every foot.
#   biped sweep data/suites/tuning_fields.yaml --out runs/sweep/tuning && biped sweep report runs/sweep/tuning
name: tuning_fields
seeds:
  tuning: [101, 300]
variants:
  - name: method
  - name: stance_damping_for_every_foot
    set: {controller.off_plan.damping_nms_rad: inherit, controller.off_plan.tilt_rad: 0}
cases:
  - generator: random_tiles
    name: tuning_fields
    seeds: tuning
