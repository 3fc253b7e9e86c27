# Rolling on the cube's edges past 20 degrees (decision 56): as
# cube_edge_rolling.yaml, 30 deg about z in 10-degree steps, two rounds of
# hinges (phi reaches about 20 deg). Sim seed 5: before the depth input
# counted the rolls' change of |F - c| back (control::Supervisor), the
# closing after each roll backed the hinged fingers off and the hand lost
# the cube in the second round (stopped at 22.0 deg); sim seeds 1-10 now
# 9/10 within 2 deg (docs/results.md).
name: ci_cube_edge_rolling_30
description: acquire the cube on its edges, rotate 30 degrees about z in 10-degree steps, rolling each finger on its edge between them
daemon_config: ../../tactusd.yaml
object: cube
grasp: cube_edge
seed: 5
sim:
  finger_type: compliant
  object_yaw_deg: 45

report:
  rotation_axis: [0, 0, 1]

limits:
  max_time_s: 900
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - set-parameter: {name: reconfigure, value: rolling}
  - acquire: {timeout_s: 30}
  - rotate: {axis: [0, 0, 1], angle_deg: 30, max_step_deg: 10, finger_model: PCwF, timeout_s: 800}
  - wait: {duration_s: 1.0}
