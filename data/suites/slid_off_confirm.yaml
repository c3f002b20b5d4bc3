# Issue 29: a foot that slid off what it touched down on (controller.clearance.slid_off_m), its
# confirmation stated before it was walked. On the phase map a block met at 0.9 of single support
# lies under the landing toe: the sole comes down on the block's edge, slides off it to the floor
# with the toe against the block's face, and the next swing's toe hits that face right after
# lift-off (held, re-landed in place, a sideways fall). With slid_off_m = 0.005 a foot lifting off
# more than 5 mm below where it touched down first rises obstacle_clearance_m above that height.
# Tuning cases (phase map noise-free and noise seed 4001, fields 3001-3060, at the commit adding
# this suite): phase map 9 walks gained / 1 lost (p = 0.021), fields 2 gained / 3 lost.
# Rule: on the fresh phase map (noise seeds 10201-10203, 270 cases), paired, two-sided exact
# McNemar at 0.05 in its favour; and on the fresh fields (10201-10300) not worse at 0.05. Both:
# the default becomes 0.005; else it stays 0 (off).
# Walked at 972b32d: phase map 201 against 189 of 270 (14 gained, 2 lost, p = 0.0042), fields 92
# against 94 of 100 (5 gained, 7 lost, p = 0.77, not worse at 0.05): confirmed by this rule and
# made the default; but fields.yaml (400 looked-at fields and height maps, which this rule left
# out) then lost clearly with it: 9 gained, 28 lost, p = 0.0026 (height maps 4 / 15). Off again
# (default 0) until its trigger spares the fields. These seeds are tuning seeds now.
#   biped sweep data/suites/slid_off_confirm.yaml --out runs/sweep/slid_off_confirm && biped sweep report runs/sweep/slid_off_confirm
name: slid_off_confirm
seeds:
  fresh: [10201, 10203]
  fields: [10201, 10300]
variants:
  - name: method
  - name: slid_off
    set: {controller.clearance.slid_off_m: 0.005}
cases:
  - generator: phase_map
    foot: both
    swing: 2
    heights_m: [0.015, 0.02, 0.025, 0.03, 0.035]
    phases: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    noise_free: false
    noise_seeds: fresh
  - generator: random_tiles
    name: fresh_fields
    seeds: fields
