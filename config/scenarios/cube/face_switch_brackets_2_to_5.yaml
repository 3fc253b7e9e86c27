# Seed 6.3.2, Figs. 6.16-6.17: a face switch from face 2 to face 5 "in between
# Lie bracket motions on the cube's vertical and flat face". As
# face_switch_2_to_5.yaml, and finger 3 first rolls on face 2 so that its
# contact moves 0.25 in along the 2-5 edge (toward +y of the palm, parallel to
# it, as the seed's wrist path shows), then goes over the edge, then does the
# same bracket on face 5; fingers 1, 2 and 4 hold throughout. Each bracket is
# a SUPCI plan of the one rolling finger (docs/manipulation.md "Brackets
# beside the switch"). Success: finger 3 touches face 5 at the end (ground
# truth) and the cube was not dropped; the summary's face_switches[].brackets
# give each bracket's contact motion on the cube, measured.
name: face_switch_brackets_2_to_5
description: finger 3 brackets 0.25 in along the edge on face 2, switches to face 5, brackets there
daemon_config: ../../tactusd.yaml
object: cube
seed: 1

# ODE's exact stepper: with QuickStep (testbed.yaml's default) the holders'
# friction creeps under finger 3's press on the top face, the cube turns
# about the axis of fingers 1 and 2 and finger 3 loses face 5 within 30 s of
# the second bracket (docs/sim.md "Friction creep").
sim:
  ode_stepper: exact

limits:
  max_time_s: 800
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  # Toward +y: toward -y the roll on face 5 stalls at the wrist (finger 3's
  # joint 4) for every placement yaw tried in the planner.
  - switch-face: {finger: 3, to_face: 5, bracket_in: [0, 0.25, 0], timeout_s: 740}
  - wait: {duration_s: 2.0}
