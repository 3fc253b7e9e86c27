# Lie brackets on the cube's faces with a three-finger hand (fingers 1, 3
# and 4; seed 5.9, and the seed ran most trials with three fingers): the
# cube's centre comes from where the fingertips point (planning::HandCentre),
# not the mean of three finger centres, which sits 1.5 in toward finger 4
# and made finger 1's plan start 37 mm deep in its face (refused).
name: ci_cube_rolling_faces_three_fingers
description: acquire the cube with fingers 1, 3, 4, rotate 10 degrees about z in 5-degree steps, rolling the fingers home on their faces between them
daemon_config: ../../tactusd.yaml
object: cube
seed: 1
sim:
  finger_type: compliant

report:
  rotation_axis: [0, 0, 1]

limits:
  max_time_s: 1500
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - set-parameter: {name: reconfigure, value: rolling}
  - acquire: {fingers: [1, 3, 4], timeout_s: 30}
  - rotate: {axis: [0, 0, 1], angle_deg: 10, max_step_deg: 5, finger_model: PCwF, timeout_s: 1400}
  - wait: {duration_s: 1.0}
