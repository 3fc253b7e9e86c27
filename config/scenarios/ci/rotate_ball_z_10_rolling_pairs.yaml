# Rolling reconfiguration with the opposite fingers rolling together (seed
# 6.4.3: "speed can be increased by performing bracket motions of each
# finger simultaneously"): as rotate_ball_z_10_rolling.yaml, but fingers 1
# and 2 roll home together while 3 and 4 hold, then 3 and 4 while 1 and 2
# hold: two rolls of ~350 s on the arm instead of four.
name: ci_rotate_ball_z_10_rolling_pairs
description: acquire, 10 deg about z in 5 deg steps, opposite fingers rolled home together between them
daemon_config: ../../tactusd.yaml
object: ball
seed: 1

report:
  rotation_axis: [0, 0, 1]

success:
  max_error_deg: 2

limits:
  max_time_s: 1500
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - set-parameter: {name: reconfigure, value: rolling}
  - set-parameter: {name: roll_together, value: opposite_pair}
  - rotate: {axis: [0, 0, 1], angle_deg: 10, max_step_deg: 5, finger_model: CF, closed_loop: true, timeout_s: 1400}
  - wait: {duration_s: 1.0}
