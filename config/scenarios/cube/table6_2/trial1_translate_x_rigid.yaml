# Seed Table 6.2, trial 1: translate 6 in along (1, 0, 0), rigid fingers, grasped on the faces. Seed result: 1.5 in.
# Fixed-point manipulation of the cube grasped on its faces (seed 6.1.2),
# PCwF for every trial (as the seed). The seed commanded 6 in and 45 deg
# (6.1.1) and ran three fingers; this runs four, rigid fingertips.
name: table6_2_trial1_translate_x_rigid
description: "Table 6.2 trial 1: translate 6 in along (1, 0, 0), rigid fingers, grasped on the faces"
daemon_config: ../../../tactusd.yaml
object: cube
seed: 1
sim:
  finger_type: rigid

limits:
  max_time_s: 300
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - translate: {displacement_in: [6, 0, 0], finger_model: PCwF, timeout_s: 200}
  - wait: {duration_s: 1.0}
