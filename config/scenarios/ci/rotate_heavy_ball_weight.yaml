# The object's weight as an input to the slip controller (seed 6.4.2: "by
# including the object's weight and compliance as inputs, the controller
# could deal with a broader class of objects"). A 3 kg ball (ten times the
# bench's), 90 deg about z in 30-degree steps with regrasps. The controller
# (config/fuzzy/slip_ball_weight.yaml, the default) is told the mass and
# closes on a firmer grip; told the bench's 0.3 kg it is the seed's
# controller, and the ball drops at the first round of regrasps
# (docs/results.md "How heavy an object").
name: ci_rotate_heavy_ball_weight
description: a 3 kg ball, its weight told to the slip controller, rotated 90 degrees about z in 30-degree steps with regrasps
daemon_config: ../../tactusd.yaml
object: ball
seed: 1
sim:
  object_mass_kg: 3

report:
  rotation_axis: [0, 0, 1]

limits:
  max_time_s: 600
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - set-parameter: {name: object_mass_kg, value: 3}
  - acquire: {timeout_s: 30}
  - rotate: {axis: [0, 0, 1], angle_deg: 90, max_step_deg: 30, finger_model: CF, timeout_s: 400}
  - wait: {duration_s: 0.5}
  - release: {timeout_s: 30}
  - wait: {duration_s: 0.5}
