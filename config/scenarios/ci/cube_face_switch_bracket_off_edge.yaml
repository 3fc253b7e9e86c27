# A switch-face whose bracket does not lie along the edge between the faces
# (here half of it is along x, across the 2-5 edge) is refused by the planner
# before finger 3 moves; the cube stays held. CI checks the refusal names it.
name: ci_cube_face_switch_bracket_off_edge
description: a face-switch bracket off the edge is refused, the cube held
daemon_config: ../../tactusd.yaml
object: cube
seed: 1

limits:
  max_time_s: 60
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - switch-face: {finger: 3, to_face: 5, bracket_in: [0.1, 0.1, 0], timeout_s: 20}
