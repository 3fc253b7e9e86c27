# Seed 6.3.2: face switching on the cube from face 2 (+x, the face finger 3
# holds) to face 5 (the top), with the edge found by the pads. The cube is
# acquired on its faces and lifted; finger 3 is placed just short of the 2-5
# edge, rolls to it until its top pad row unloads, pivots over the edge and
# rolls on the top face, while fingers 1, 2 and 4 hold
# (docs/manipulation.md "Face switching on the cube"). Success: finger 3
# touches face 5 at the end (ground truth) and the cube was not dropped.
name: face_switch_2_to_5
description: acquire the cube, then finger 3 from face 2 over the edge onto face 5
daemon_config: ../../tactusd.yaml
object: cube
seed: 1

limits:
  max_time_s: 250
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - switch-face: {finger: 3, to_face: 5, timeout_s: 200}
  - wait: {duration_s: 2.0}
