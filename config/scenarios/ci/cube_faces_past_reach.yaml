# The cube on its faces, about x (decision 59): 60 deg in 30-degree steps.
# After the first step fingers 3 and 4, on the faces the axis goes through,
# meet their faces square at home and regrasp; the home poses of fingers 1
# and 2 would meet their faces 30 deg obliquely, so they are carried on as
# they are. The second step takes finger 1's elbow singular 25 deg into it;
# the planner refuses it and the rotation stops there with the cube held at
# 30 deg, a named outcome, not a drop.
name: ci_cube_faces_past_reach
description: acquire the cube on its faces, command 60 degrees about x in 30-degree steps; fingers 3 and 4 regrasp, 1 and 2 do not, the second step is refused at the arms' reach and the cube stays held at 30 degrees

daemon_config: ../../tactusd.yaml
object: cube
seed: 1
sim:
  finger_type: compliant

report:
  rotation_axis: [1, 0, 0]

limits:
  max_time_s: 120
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - rotate: {axis: [1, 0, 0], angle_deg: 60, max_step_deg: 30, finger_model: PCwF, timeout_s: 100}
  - wait: {duration_s: 1.0}
