# Seed Table 6.4 row 2 (open loop): 45 deg about z, max fixed-point 15 deg, 3 bracket iterations. Seed result: complete, 38 deg.
# Here: the same fixed-point steps (CF), and between steps every finger in
# turn rolls back to its home contact by Lie brackets while the others hold
# (manipulate.reconfigure: rolling, set below; SUPCI to 1e-4 rad in 27
# sub-moves, streamed at DT 8), then goes on without closing (open loop).
name: rolling_table6_4_row2_z45_step15
description: "Table 6.4 row 2 (open loop): 45 deg about z, max fixed-point 15 deg, 3 bracket iterations"
daemon_config: ../../tactusd.yaml
object: ball
seed: 1

report:
  rotation_axis: [0, 0, 1]

limits:
  max_time_s: 20000
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - set-parameter: {name: reconfigure, value: rolling}
  - rotate: {axis: [0, 0, 1], angle_deg: 45, max_step_deg: 15, finger_model: CF, closed_loop: false, timeout_s: 19000}
  - wait: {duration_s: 1.0}
