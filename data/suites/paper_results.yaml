# Issue 29, item 5 (honest paper results): the paper's cases with sensor noise over 40 fresh
# noise seeds, the attitude from the controller's filter: the 2 cm block (detected, released,
# landing near the plan), the 3 cm block (not released, landing near its lift-off point), an
# early and a late landing (Fig. 3), with the method, the paper's method without the additions,
# and without the trajectory change ("without a trajectory change the robot falls").
#   biped sweep data/suites/paper_results.yaml --out runs/sweep/paper_results && biped sweep report runs/sweep/paper_results
name: paper_results
seeds:
  fresh: [5001, 5040]     # first reported at the commit that added this suite: a tuning range after it
variants:
  - name: method
  - name: paper_only                # the paper's method: no addition beyond it
    set: {controller.additions: none}
  - name: no_swing_replan           # no stop on collision, no retarget on release
    set: {controller.reactive.swing_replan: false}
cases:
  - generator: scenarios
    name: paper
    files: [../scenarios/paper_2cm.yaml, ../scenarios/paper_3cm.yaml, ../scenarios/early_contact.yaml,
            ../scenarios/late_contact.yaml]
    noise_seeds: fresh
