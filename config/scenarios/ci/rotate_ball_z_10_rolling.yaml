# Rolling reconfiguration in the sequence (seed 5.12-5.13): acquire, then 10
# degrees about z in two 5-degree fixed-point steps (CF); between them every
# finger in turn rolls back to its home contact by Lie brackets (the
# planner's checked SUPCI reconfiguration, streamed at DT 8) while the other
# three hold, and closes under the slip controller. About 350 s on the arm
# per finger; the run is ~1 400 s of simulated time (docs/manipulation.md).
name: ci_rotate_ball_z_10_rolling
description: acquire, 10 deg about z in 5 deg steps, every finger rolled home between them
daemon_config: ../../tactusd.yaml
object: ball
seed: 1

report:
  rotation_axis: [0, 0, 1]

success:
  max_error_deg: 2

limits:
  max_time_s: 2400
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - set-parameter: {name: reconfigure, value: rolling}
  - rotate: {axis: [0, 0, 1], angle_deg: 10, max_step_deg: 5, finger_model: CF, closed_loop: true, timeout_s: 2300}
  - wait: {duration_s: 1.0}
