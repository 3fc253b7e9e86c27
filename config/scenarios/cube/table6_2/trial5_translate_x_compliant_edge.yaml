# Seed Table 6.2, trial 5: translate 6 in along (1, 0, 0), compliant fingers, grasped on the edges. Seed result: not measured (translated on the edges, Fig. 6.10).
# The cube turned 45 deg on its pedestal so that its vertical edges face
# the fingers; the fingers close from the cube_edge acquisition (testbed.yaml)
# under the depth-input slip controller (config/fuzzy/slip_cube_depth.yaml,
# seed 6.4.2). PCwF for every trial (as the seed), four fingers.
name: table6_2_trial5_translate_x_compliant_edge
description: "Table 6.2 trial 5: translate 6 in along (1, 0, 0), compliant fingers, grasped on the edges"
daemon_config: ../../../tactusd.yaml
object: cube
grasp: cube_edge
seed: 1
sim:
  finger_type: compliant
  object_yaw_deg: 45

limits:
  max_time_s: 300
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - translate: {displacement_in: [6, 0, 0], finger_model: PCwF, timeout_s: 200}
  - wait: {duration_s: 1.0}
