# Rotation beyond one fixed-point step: 180 degrees about (-1, 1, 1) in 30-degree
# fixed-point steps (CF), every finger regrasped between steps (back off,
# return to its home contact, close under the slip controller), then release.
name: rotate_ball_axis_180
description: acquire and lift the ball, rotate it 180 degrees about (-1, 1, 1) in 30-degree steps with regrasps, release it
daemon_config: ../tactusd.yaml
object: ball
seed: 1

report:
  rotation_axis: [-0.5773502691896258, 0.5773502691896258, 0.5773502691896258]

limits:
  max_time_s: 1500
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - rotate: {axis: [-1, 1, 1], angle_deg: 180, max_step_deg: 30, finger_model: CF, timeout_s: 1200}
  - wait: {duration_s: 0.5}
  - release: {timeout_s: 30}
  - wait: {duration_s: 0.5}
