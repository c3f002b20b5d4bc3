# The robustness rate on random tile fields (every tile its own corners in 0-3 cm, and height
# maps), on seeds kept for tuning and on fresh seeds. Defaults are chosen on `tuning` only and
# reported on `fresh`; a fresh range that has been looked at becomes a tuning range (3001-3200
# were first reported at the commit that added this suite: take new ones for the next claim).
#   biped sweep data/suites/fields.yaml --out runs/sweep/fields && biped sweep report runs/sweep/fields
name: fields
seeds:
  tuning: [101, 300]
  fresh: [3001, 3200]
variants:
  - name: method
cases:
  - generator: random_tiles
    name: fresh_fields
    seeds: fresh
  - generator: random_tiles
    name: fresh_height_maps
    seeds: fresh
    layout: height_map
