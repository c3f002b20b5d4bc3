# The walks whose command streams (summary `command_hash`) tests/sweep/runner_test.cpp compares
# with tests/sweep/data/command_hashes.tsv: every scenario, a dozen random tile fields and a few
# noise seeds of the paper cases. A change of the controller that is meant to keep its behaviour
# keeps these hashes; one that is not updates the file in a commit of its own, with the reason.
#   biped sweep data/suites/command_hashes.yaml --out runs/sweep/hashes
name: command_hashes
variants:
  - name: default
cases:
  - generator: scenarios
    name: scenarios
    files: [../scenarios/early_contact.yaml, ../scenarios/flat.yaml, ../scenarios/folded_tile.yaml,
            ../scenarios/late_contact.yaml, ../scenarios/outward_tiles.yaml, ../scenarios/paper_2cm.yaml,
            ../scenarios/paper_3cm.yaml, ../scenarios/ramp_landing.yaml, ../scenarios/random_tiles.yaml,
            ../scenarios/rim_pivot.yaml, ../scenarios/rough.yaml, ../scenarios/side_slope.yaml,
            ../scenarios/slope_landing.yaml, ../scenarios/stand.yaml, ../scenarios/step_up.yaml,
            ../scenarios/tile_rims.yaml]
  - generator: scenarios
    name: noise
    files: [../scenarios/paper_2cm.yaml, ../scenarios/paper_3cm.yaml]
    noise_seeds: [21, 23]
  - generator: random_tiles
    name: fields
    seeds: [1, 12]
