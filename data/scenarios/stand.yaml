# Stand the robot in half-sitting on flat ground, held by its joint servos, for 10 s.
name: stand
duration_s: 10.0
seed: 1
robot:
  upper_body: locked   # locked | full
# No terrain (flat floor) and no walk section: stand still.
