# Seed Table 6.2, trial 4: rotate 45 deg about (0, 0, 1), compliant fingers, grasped on the faces. Seed result: 46 deg.
# Fixed-point manipulation of the cube grasped on its faces (seed 6.1.2),
# PCwF for every trial (as the seed). The seed commanded 6 in and 45 deg
# (6.1.1) and ran three fingers; this runs four, compliant fingertips.
name: table6_2_trial4_rotate_z_compliant
description: "Table 6.2 trial 4: rotate 45 deg about (0, 0, 1), compliant fingers, grasped on the faces"
daemon_config: ../../../tactusd.yaml
object: cube
seed: 1
sim:
  finger_type: compliant

report:
  rotation_axis: [0, 0, 1]

limits:
  max_time_s: 300
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - rotate: {axis: [0, 0, 1], angle_deg: 45, max_step_deg: 45, finger_model: PCwF, timeout_s: 200}
  - wait: {duration_s: 1.0}
