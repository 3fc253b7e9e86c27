# Joint zero-offset calibration by touch (docs/calibration.md): with seed 3's
# random offsets (±0.5 deg per joint, unknown to the controller) and pad
# noise, every finger touches the ball on its stand at the configured poses
# (config/tactusd.yaml calibration.touches_deg); the daemon estimates and
# applies the offsets. tests/app/scenario_test.cc checks the estimate
# against the truth in the summary's `calibration` block.
name: ci_calibrate_ball
description: calibrate the joint zero offsets by touching the ball on its stand (seed 3, ±0.5 deg offsets, pad noise)
daemon_config: ../../tactusd.yaml
object: ball
seed: 3

perturb:
  zero_offset_deg: 0.5
  pad_noise_sigma_v: 0.002

limits:
  max_time_s: 400
  heartbeat_period_s: 0.1
  settle_s: 0.2

steps:
  - enable
  - calibrate: {timeout_s: 300}
