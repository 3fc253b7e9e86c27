# CI's short version of cube/face_switch_brackets_2_to_5.yaml (seed 6.3.2,
# Figs. 6.16-6.17): finger 3 brackets 0.1 in along the 2-5 edge on face 2,
# goes over the edge onto face 5 and brackets there, fingers 1, 2 and 4
# holding. About 380 s simulated, 25 s of wall time.
name: ci_cube_face_switch_brackets
description: finger 3 brackets 0.1 in on face 2, switches to face 5, brackets there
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
  max_time_s: 700
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - switch-face: {finger: 3, to_face: 5, bracket_in: [0, 0.1, 0], timeout_s: 640}
  - wait: {duration_s: 1.0}
