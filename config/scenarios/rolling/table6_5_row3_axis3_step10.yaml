# Seed Table 6.5 row 3 (closed loop): about (-sqrt3/2,-1/2,1), max fixed-point 10 deg, 3 bracket iterations (60 deg commanded here). Seed result: 50 deg, failed to set finger 4 during the 2nd bracket, dropped the ball after 50 deg.
# Here: the same fixed-point steps (CF), and between steps every finger in
# turn rolls back to its home contact by Lie brackets while the others hold
# (manipulate.reconfigure: rolling, set below; SUPCI to 1e-4 rad in 27
# sub-moves, streamed at DT 8), then closes under the slip controller (closed loop).
name: rolling_table6_5_row3_axis3_step10
description: "Table 6.5 row 3 (closed loop): about (-sqrt3/2,-1/2,1), max fixed-point 10 deg, 3 bracket iterations (60 deg commanded here)"
daemon_config: ../../tactusd.yaml
object: ball
seed: 1

report:
  rotation_axis: [-0.6123724356957945, -0.3535533905932738, 0.7071067811865476]

limits:
  max_time_s: 20000
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - set-parameter: {name: reconfigure, value: rolling}
  - rotate: {axis: [-0.6123724356957945, -0.3535533905932738, 0.7071067811865476], angle_deg: 60, max_step_deg: 10, finger_model: CF, closed_loop: true, timeout_s: 19000}
  - wait: {duration_s: 1.0}
