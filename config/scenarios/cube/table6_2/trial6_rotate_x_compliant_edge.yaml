# Seed Table 6.2, trial 6: rotate 45 deg about (1, 0, 0), compliant fingers, grasped on the edges. Seed result: not measured (rotated on the edges, not pictured).
# The cube turned 45 deg on its pedestal so that its vertical edges face
# the fingers; the fingers close from the cube_edge acquisition (testbed.yaml)
# under the depth-input slip controller (config/fuzzy/slip_cube_depth.yaml,
# seed 6.4.2). PCwF for every trial (as the seed), four fingers. In two
# steps of 22.5 deg with a regrasp between: one 45 deg step takes finger 1
# past its joint limits at 36 deg (the edges are 4.066 in out, not 2.875),
# and after a second 15 deg step a finger returning home meets the turned
# cube's face rather than its edge and the hand loses it (docs/results.md).
name: table6_2_trial6_rotate_x_compliant_edge
description: "Table 6.2 trial 6: rotate 45 deg about (1, 0, 0), compliant fingers, grasped on the edges"
daemon_config: ../../../tactusd.yaml
object: cube
grasp: cube_edge
seed: 1
sim:
  finger_type: compliant
  object_yaw_deg: 45

report:
  rotation_axis: [1, 0, 0]

limits:
  max_time_s: 400
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - rotate: {axis: [1, 0, 0], angle_deg: 45, max_step_deg: 22.5, finger_model: PCwF, timeout_s: 300}
  - wait: {duration_s: 1.0}
