# Seed Table 6.2 trial 6 with the seed's 6.3.1 rolling on the edges: rotate 45 deg about (1, 0, 0), compliant fingers, grasped on the edges. Seed result: "the entire Lie bracket motion was completed without the finger slipping between faces".
# As cube/table6_2/trial6_rotate_x_compliant_edge.yaml (two 22.5 deg
# steps, PCwF), but between the steps every finger rolls on its edge back
# to its home orientation (decision 56) instead of regrasping. Fingers 1
# and 2 roll 14-17 mm along their edges, which turns them back; fingers 3
# and 4 sit on the rotation axis, where the step spun them about their own
# axes, which no roll undoes, so they stay. Sim seeds 1-10: 45.06-45.12 deg
# (regrasping: 43.66-43.85 deg; docs/results.md).
name: rolling_table6_2_trial6_rotate_x_edge
description: "Table 6.2 trial 6 with rolling on the edges: rotate 45 deg about (1, 0, 0), compliant fingers"
daemon_config: ../../tactusd.yaml
object: cube
grasp: cube_edge
seed: 1
sim:
  finger_type: compliant
  object_yaw_deg: 45

report:
  rotation_axis: [1, 0, 0]

limits:
  max_time_s: 600
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - set-parameter: {name: reconfigure, value: rolling}
  - acquire: {timeout_s: 30}
  - rotate: {axis: [1, 0, 0], angle_deg: 45, max_step_deg: 22.5, finger_model: PCwF, timeout_s: 500}
  - wait: {duration_s: 1.0}
