# The results of the reactive swing-foot control (README, docs/results.md): the paper's scenarios
# and the 20 seeded random tile fields of the robustness test (every tile its own corners in 0-3 cm,
# and height maps whose tiles share their corners), with the method and each ablation.
#   biped sweep data/suites/results.yaml --out runs/sweep/results && biped sweep report runs/sweep/results
name: results
seeds:
  issue: [1, 20]          # the robustness test's fields; looked at in logs while defaults were found
variants:
  - name: method
  - name: no_swing_replan           # no stop on collision, no retarget on release
    set: {controller.reactive.swing_replan: false}
  - name: no_phase_gains            # the swing foot as stiff as the stance foot
    set: {controller.reactive.phase_gains: false}
  - name: no_update_timing          # single support not shortened or extended by the contacts
    set: {controller.reactive.update_timing: false}
  - name: no_replan_at_detection    # the stop position reaches the pattern generator only at the landing
    set: {controller.reactive.replan_on_contact: false}
cases:
  - generator: scenarios
    name: paper
    files: [../scenarios/paper_2cm.yaml, ../scenarios/paper_3cm.yaml, ../scenarios/early_contact.yaml,
            ../scenarios/late_contact.yaml, ../scenarios/slope_landing.yaml, ../scenarios/ramp_landing.yaml,
            ../scenarios/rough.yaml]
  - generator: random_tiles
    name: fields
    seeds: issue
    layout: independent
  - generator: random_tiles
    name: height_maps
    seeds: issue
    layout: height_map
