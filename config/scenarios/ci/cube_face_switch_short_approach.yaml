# The face switch with brackets (face_switch_brackets_2_to_5.yaml) under
# calibration error: +-0.5 deg joint zero offsets (not calibrated) and 2 mV
# of pad noise, drawn from sim seed 2, where the placement after the first
# bracket lands low and the approach to the edge ends on face 2 with no edge
# felt. The supervisor goes on, one overshoot further
# (manipulate.edge_approach_retries), the pads then feel the edge, and
# finger 3 ends on face 5 (before the retry: a fault, docs/results.md).
name: ci_cube_face_switch_short_approach
description: the bracketed face switch with zero offsets, where the first approach falls short of the edge
daemon_config: ../../tactusd.yaml
object: cube
seed: 2

sim:
  ode_stepper: exact

perturb:
  zero_offset_deg: 0.5
  pad_noise_sigma_v: 0.002

limits:
  max_time_s: 800
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - switch-face: {finger: 3, to_face: 5, bracket_in: [0, 0.25, 0], timeout_s: 740}
  - wait: {duration_s: 2.0}
