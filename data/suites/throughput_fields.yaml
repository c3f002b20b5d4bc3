# Sweep throughput on 200 random tile fields (the tuning seeds of fields.yaml, the method only):
# what bench_sweep measures for issue 32 (a sweep within 1.1x of its walks' CPU time / cores).
#   build/bench/bench_sweep --suite data/suites/throughput_fields.yaml --jobs 2
name: throughput_fields
seeds:
  tuning: [101, 300]
variants:
  - name: method
cases:
  - generator: random_tiles
    name: fields
    seeds: tuning
