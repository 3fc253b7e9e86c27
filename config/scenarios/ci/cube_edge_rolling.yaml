# Rolling on the cube's edges (seed 6.3.1: "after the cube was grasped on
# its edges, the entire Lie bracket motion was completed without the finger
# slipping between faces due to the compliance of the finger"). The cube
# turned 45 deg on its pedestal, the compliant fingers on its vertical
# edges (the cube_edge acquisition, depth-input slip controller); between
# two 10-degree fixed-point steps about z each finger rolls on its edge back
# to its home orientation (the hinge about the edge; docs/manipulation.md
# "Rolling on an edge"), one at a time while the other three hold. Sim
# seeds 1-10: 10/10 within 0.5 deg; regrasping instead dropped the cube in
# all ten (docs/results.md).
name: ci_cube_edge_rolling
description: acquire the cube on its edges, rotate 20 degrees about z in 10-degree steps, rolling each finger on its edge between them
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
  - rotate: {axis: [0, 0, 1], angle_deg: 20, max_step_deg: 10, finger_model: PCwF, timeout_s: 800}
  - wait: {duration_s: 1.0}
