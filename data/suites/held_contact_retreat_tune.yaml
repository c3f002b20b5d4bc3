# Issue 29, phase map: a vertical contact while a held foot is above where it was stopped is not
# a landing (controller.release.retreat_on_held_contact): the foot retreats behind where it
# touched and lands in front of the obstacle. Why: at 3.5 cm (as high as the swing's apex) the
# held toe stays against the block's face; when the swing descends, the face's friction on the
# toe reads as a vertical contact 3.6 cm up, the foot "lands" there and the robot falls
# (phase_map/right/h0.035/p0.1/clean; with the switch it walks). Tuning cases only.
name: held_contact_retreat_tune
seeds:
  fields: [3001, 3100]
  height_maps: [3001, 3100]
  noise: [5001, 5020]
  phase_map_noise: [4001, 4001]
variants:
  - name: lands_there
  - name: retreats
    set: {controller.release.retreat_on_held_contact: true}
cases:
  - generator: random_tiles
    name: fields
    seeds: fields
  - generator: random_tiles
    name: height_maps
    seeds: height_maps
    layout: height_map
  - generator: scenarios
    name: paper
    files: [../scenarios/paper_2cm.yaml, ../scenarios/paper_3cm.yaml]
    noise_seeds: noise
  - generator: phase_map
    foot: both
    swing: 2
    heights_m: [0.015, 0.02, 0.025, 0.03, 0.035]
    phases: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    noise_free: true
    noise_seeds: phase_map_noise
