# Issue 29, item 4: the lead at the rim (controller.off_plan.lead_at_rim), a third confirmation,
# stated before it is walked. Removed at 06a559c because two fresh confirmations did not reach
# 0.05 (16 / 7, p = 0.093; 35 / 22, p = 0.111), though every run pointed its way and fields.yaml
# lost 33 / gained 13 (p = 0.0045) without it. Here, 1000 new fresh cases (fields 8701-9500,
# height maps 8501-8700), sized for about 140 discordant pairs: the method with the lead against
# it switched off, at the build just before its removal, paired, two-sided exact McNemar at 0.05.
# p < 0.05 in its favour brings it back as the default; anything else leaves it removed.
# Walked at beed76b: the method 920 / 1000 (92.0 %, 90.2-93.5 %), without the lead 883 / 1000
# (88.3 %); 76 / 39 discordant, p = 0.00072 (fields 70 / 36, p = 0.0012; height maps 6 / 3):
# confirmed, the lead is back as the default (parameter schema 6). These seeds are tuning seeds now.
#   biped sweep data/suites/lead_at_rim_decide.yaml --out runs/sweep/lead_at_rim_decide && biped sweep report runs/sweep/lead_at_rim_decide
name: lead_at_rim_decide
seeds:
  fresh: [8701, 9500]
variants:
  - name: method
  - name: no_lead_at_rim
    set:
      controller.off_plan.lead_at_rim: false
cases:
  - generator: random_tiles
    name: fresh_fields
    seeds: fresh
  - generator: random_tiles
    name: fresh_height_maps
    seeds: [8501, 8700]
    layout: height_map
