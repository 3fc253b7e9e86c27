# Lie brackets on the cube's faces (seed 5.9): between two 5-degree
# fixed-point steps about z each finger rolls back to its home contact on
# the face under it, as a sphere on that face's plane, one finger at a time
# while the other three hold (the seed's way; with roll_together:
# opposite_pair the cube slid 0.74 in down in the grasp).
name: ci_cube_rolling_faces
description: acquire the cube, rotate 10 degrees about z in 5-degree steps, rolling the fingers home on their faces between them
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
  - acquire: {timeout_s: 30}
  - rotate: {axis: [0, 0, 1], angle_deg: 10, max_step_deg: 5, finger_model: PCwF, timeout_s: 1400}
  - wait: {duration_s: 1.0}
