# Issue 29, item 4: the confirmation of the lead at the rim (controller.off_plan.lead_at_rim),
# decided before it was walked: on tuning cases it helped alone (p = 0.0072), on the first fresh
# cases it pointed the same way without reaching 0.05 (16 / 7, p = 0.093, additions_confirm.yaml).
# Here, on new fresh cases: the method against the lead switched off, paired, two-sided exact
# McNemar at 0.05; p < 0.05 in its favour keeps it, anything else removes it.
# Walked at 846acca (method 370 / 400, without the lead 357 / 400; 35 / 22 discordant, p = 0.111):
# not confirmed, so the lead was removed (parameter schema 5); a larger run stated in advance
# (lead_at_rim_decide.yaml, 1000 new fresh cases) then confirmed it and it came back (schema 6).
#   biped sweep data/suites/lead_at_rim_confirm.yaml --out runs/sweep/lead_at_rim_confirm && biped sweep report runs/sweep/lead_at_rim_confirm
name: lead_at_rim_confirm
seeds:
  fresh: [8401, 8700]
variants:
  - name: method
  - name: no_lead_at_rim
    set: {controller.off_plan.lead_at_rim: false}
cases:
  - generator: random_tiles
    name: fresh_fields
    seeds: fresh
  - generator: random_tiles
    name: fresh_height_maps
    seeds: [8401, 8500]
    layout: height_map
