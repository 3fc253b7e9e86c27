# Seed Table 6.2, trial 3: translate 6 in along (0, 0, 1), rigid fingers, grasped on the edges. Seed result: none ("the robots are unable to acquire the cube along its edges", 6.1.3).
# The cube turned 45 deg on its pedestal so that its vertical edges face
# the fingers; the fingers close from the cube_edge acquisition (testbed.yaml)
# under the depth-input slip controller (config/fuzzy/slip_cube_depth.yaml,
# seed 6.4.2). PCwF for every trial (as the seed), four fingers.
name: table6_2_trial3_translate_z_rigid_edge
description: "Table 6.2 trial 3: translate 6 in along (0, 0, 1), rigid fingers, grasped on the edges"
daemon_config: ../../../tactusd.yaml
object: cube
grasp: cube_edge
seed: 1
sim:
  finger_type: rigid
  object_yaw_deg: 45

limits:
  max_time_s: 300
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - translate: {displacement_in: [0, 0, 6], finger_model: PCwF, timeout_s: 200}
  - wait: {duration_s: 1.0}
