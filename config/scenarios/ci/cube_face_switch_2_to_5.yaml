# CI's short version of the cube scenarios (cube/): acquire the cube, turn it
# 15 degrees about z (fixed point, PCwF, as seed Table 6.2), then finger 3
# goes from face 2 over the edge onto face 5 (seed 6.3.2), the edge felt by
# its pads.
name: ci_cube_face_switch_2_to_5
description: acquire the cube, rotate 15 degrees about z, then switch finger 3 from face 2 to face 5
daemon_config: ../../tactusd.yaml
object: cube
seed: 1

report:
  rotation_axis: [0, 0, 1]

success:
  # 15.0 deg with the no-rolling PCwF plan (decision 40; the seed's plan read
  # 22.7 deg here). The rigid-tip rotation of Table 6.2 is 15 % over.
  max_error_deg: 2

limits:
  max_time_s: 150
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - rotate: {axis: [0, 0, 1], angle_deg: 15, max_step_deg: 15, finger_model: PCwF, timeout_s: 60}
  - switch-face: {finger: 3, to_face: 5, timeout_s: 90}
  - wait: {duration_s: 1.0}
