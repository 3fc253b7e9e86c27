# A translation, then a rotation with regrasps: after the translation the
# fingers' home grasp is where the translation left them (the object's
# centre moved with it), so the regrasps return there, not to where the
# acquire left them 1 in away (they did, and the ball was dropped).
name: ci_translate_then_rotate_ball
description: acquire the ball, translate it 1 in along x, rotate it 30 degrees about z in two steps with regrasps
daemon_config: ../../tactusd.yaml
object: ball
seed: 1

report:
  rotation_axis: [0, 0, 1]

limits:
  max_time_s: 200
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - translate: {displacement_in: [1, 0, 0], finger_model: CF, timeout_s: 60}
  - rotate: {axis: [0, 0, 1], angle_deg: 30, max_step_deg: 15, finger_model: CF, timeout_s: 150}
  - wait: {duration_s: 1.0}
