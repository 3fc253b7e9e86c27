# Rolling on the cube's edges past its range (decision 56, docs/results.md
# "Why rolling on the edges ends near 30 deg"): 45 deg about z in 15-degree
# steps. Each round of hinges walks every contact round its edge by the step
# (phi 15, then 30 deg); the roll that would take phi past 25 deg is refused
# and, the cube held on its edges, the rotation stops there with the cube
# held rather than regrasping (which drops it). Before, the second round lost
# the cube on 6 of 10 seeds and stopped on the drop check on the others.
name: ci_cube_edge_rolling_past_range
description: acquire the cube on its edges, command 45 degrees about z in 15-degree steps; the roll that would leave the edge's range is refused and the cube stays held at 30 degrees

daemon_config: ../../tactusd.yaml
object: cube
grasp: cube_edge
seed: 1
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
  - rotate: {axis: [0, 0, 1], angle_deg: 45, max_step_deg: 15, finger_model: PCwF, timeout_s: 800}
  - wait: {duration_s: 1.0}
