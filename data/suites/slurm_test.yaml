# Six short walks for the Slurm test (tests/sweep/slurm_sweep_test.sh): three random tile fields
# of four steps, with and without the swing replanning.
name: slurm_test
variants:
  - name: method
  - name: no_swing_replan
    set: {controller.reactive.swing_replan: false}
cases:
  - generator: random_tiles
    name: fields
    seeds: [1, 3]
    steps: 4
