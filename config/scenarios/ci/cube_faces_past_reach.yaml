# The cube on its faces, past the arms' reach (decision 59): 90 deg about z
# in 30-degree steps. Without regrasps (none restores the face grasp short
# of 90 deg) the arms carry the cube about 75 deg before finger 1's elbow
# is singular; the planner refuses the third step and the rotation stops
# there with the cube held at 60 deg, a named outcome, not a drop.
name: ci_cube_faces_past_reach
description: acquire the cube on its faces, command 90 degrees about z in 30-degree steps; the third step is refused at the arms' reach and the cube stays held at 60 degrees

daemon_config: ../../tactusd.yaml
object: cube
seed: 1
sim:
  finger_type: compliant

report:
  rotation_axis: [0, 0, 1]

limits:
  max_time_s: 120
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - rotate: {axis: [0, 0, 1], angle_deg: 90, max_step_deg: 30, finger_model: PCwF, timeout_s: 100}
  - wait: {duration_s: 1.0}
