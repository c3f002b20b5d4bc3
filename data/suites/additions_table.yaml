# Issue 29, item 4 (the README's ablation table of the additions): the paper's method alone
# (controller.additions: none), the paper's method with each group of additions beyond it alone,
# and all of them (the method), on the same fresh cases with sensor noise: the paper's four
# scenarios over fresh noise seeds, fresh random tile fields and height maps. (The ZMP inward
# offset and the IK clamp are not in a group: they are on in every variant.)
#   biped sweep data/suites/additions_table.yaml --out runs/sweep/additions_table && biped sweep report runs/sweep/additions_table
name: additions_table
seeds:
  fresh: [8101, 8140]     # reported at the commit that added this suite
  noise: [8101, 8105]
variants:
  - name: method
  - name: paper_only
    set: {controller.additions: none}
  - name: paper_and_release
    set: {controller.additions: release}
  - name: paper_and_clearance
    set: {controller.additions: clearance}
  - name: paper_and_landing
    set: {controller.additions: landing}
  - name: paper_and_off_plan
    set: {controller.additions: off_plan}
  - name: paper_and_ground_follow
    set: {controller.additions: ground_follow}
cases:
  - generator: scenarios
    name: paper
    files: [../scenarios/paper_2cm.yaml, ../scenarios/paper_3cm.yaml, ../scenarios/early_contact.yaml,
            ../scenarios/late_contact.yaml]
    noise_seeds: noise
  - generator: random_tiles
    name: fields
    seeds: fresh
  - generator: random_tiles
    name: height_maps
    seeds: fresh
    layout: height_map
