# CI's short version of Table 6.2's edge grasps (cube/table6_2/trial5...):
# the cube turned 45 deg on its pedestal, the compliant fingers close on its
# vertical edges from the cube_edge acquisition under the depth-input slip
# controller (seed 6.4.2), lift it, and translate it 2 in along x (PCwF).
name: ci_cube_edge_translate_x
description: acquire the cube on its edges (turned 45 deg), translate it 2 in along x
daemon_config: ../../tactusd.yaml
object: cube
grasp: cube_edge
seed: 1
sim:
  finger_type: compliant
  object_yaw_deg: 45

limits:
  max_time_s: 120
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - translate: {displacement_in: [2, 0, 0], finger_model: PCwF, timeout_s: 60}
  - wait: {duration_s: 1.0}
