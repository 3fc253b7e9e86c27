# Seed Table 6.1, trial 4: rotate 45 deg about (1, 0, 0), SF. Seed result: 45 deg.
# One fixed-point motion of the held ball (seed 6.1.1:
# 6 in translations and 45 deg rotations commanded, straight-line trajectory).
# The seed ran three fingers (robot 2 out); this runs four. One 45 deg step
# about x is out of reach for the lifted ball (finger 1 meets a joint limit at
# 36 deg), so the supervisor rotates in two 22.5 deg steps and regrasps each
# finger between them, the seed's own stepping (docs/results.md).
name: trial4_rotate_x_sf
description: "Table 6.1 trial 4: rotate 45 deg about (1, 0, 0), SF"
daemon_config: ../../tactusd.yaml
object: ball
seed: 1

report:
  rotation_axis: [1, 0, 0]

limits:
  max_time_s: 300
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - rotate: {axis: [1, 0, 0], angle_deg: 45, max_step_deg: 22.5, finger_model: SF, timeout_s: 200}
  - wait: {duration_s: 1.0}
