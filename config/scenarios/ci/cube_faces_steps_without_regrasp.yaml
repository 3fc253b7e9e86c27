# The cube on its faces, past one step (decision 59, docs/results.md
# "Regrasping on the cube's faces"): 60 deg about z in 30-degree steps.
# After the first step a regrasping finger's home pose would meet the turned
# cube's face 30 deg obliquely, off its opposite finger's normal, and the
# cube turned under the closing finger (45 -> 35 deg) and dropped; the
# regrasps now run only at a turn in the cube's symmetry group, so the two
# steps follow each other. Before, the cube dropped at 21.6 deg (sim seed 1).
name: ci_cube_faces_steps_without_regrasp
description: acquire the cube on its faces, command 60 degrees about z in 30-degree steps; no regrasp at 30 degrees, the cube held and turned 60 degrees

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
  - rotate: {axis: [0, 0, 1], angle_deg: 60, max_step_deg: 30, finger_model: PCwF, timeout_s: 100}
  - wait: {duration_s: 1.0}
