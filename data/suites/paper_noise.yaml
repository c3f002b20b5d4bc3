# The paper's two block heights with sensor noise over 20 seeds, the method against the ablations
# whose contrast shows only with noise (the single-seed pins the closed-loop tests once had).
#   biped sweep data/suites/paper_noise.yaml --out runs/sweep/paper_noise && biped sweep report runs/sweep/paper_noise
name: paper_noise
seeds:
  tuning: [21, 40]        # looked at while the release deadline and the timing rules were found
variants:
  - name: method
  - name: no_update_timing
    set: {controller.reactive.update_timing: false}
  - name: no_replan_at_detection
    set: {controller.reactive.replan_on_contact: false}
  - name: no_retreat_at_deadline
    set: {controller.release.retreat_at_deadline: false}
cases:
  - generator: scenarios
    name: paper
    files: [../scenarios/paper_2cm.yaml, ../scenarios/paper_3cm.yaml]
    noise_seeds: tuning
