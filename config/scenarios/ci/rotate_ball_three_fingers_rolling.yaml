# The seed's three-finger hand (fingers 1, 3, 4) rolling each finger home by
# Lie brackets while the other two hold (Table 6.5 row 2's first round,
# docs/results.md "With the seed's three fingers"): 15 deg about (-1, 1, 1),
# the three rolls, then 1 deg more. Finger 4's roll stalls at the wrist in
# the measured chart and with the chart turned 45, -45 and 90 deg; turned
# -90 deg it rolls (reconfiguration.retry_chart_turns_deg). Three fingers
# cannot regrasp instead, so without that turn the rotation stops at 15 deg.
name: ci_rotate_ball_three_fingers_rolling
description: three-finger acquire (1, 3, 4), 16 degrees about (-1, 1, 1) in 15-degree steps, each finger rolled home between them while two hold
daemon_config: ../../tactusd.yaml
object: ball
seed: 1

report:
  rotation_axis: [-0.5773502691896258, 0.5773502691896258, 0.5773502691896258]

limits:
  max_time_s: 5000
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {fingers: [1, 3, 4], timeout_s: 30}
  - set-parameter: {name: reconfigure, value: rolling}
  - rotate: {axis: [-0.5773502691896258, 0.5773502691896258, 0.5773502691896258], angle_deg: 16, max_step_deg: 15, finger_model: CF, closed_loop: true, timeout_s: 4500}
  - wait: {duration_s: 1.0}
