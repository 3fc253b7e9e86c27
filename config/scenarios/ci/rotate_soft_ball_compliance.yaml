# The object's compliance as an input to the slip controller (seed 6.4.2: "by
# including the object's weight and compliance as inputs, the controller
# could deal with a broader class of objects"). A soft ball (2000 N/m, a
# tenth of the bench's): on it the pads read less of the same grip, so the
# seed's controller squeezes it about 20 mm deeper and the planner refuses
# the rotation (a link would pass through the ball). The acquire measures the
# compliance from the finger pairs' widths against their pad volts (about
# 22 mm/V here, 4 for the bench's ball) and the controller
# (config/fuzzy/slip_ball_object.yaml, the default) settles on a shallower
# grip; 90 deg about z in 30-degree steps with regrasps (docs/results.md
# "How soft an object").
name: ci_rotate_soft_ball_compliance
description: a soft ball (2000 N/m), its compliance measured by the acquire, rotated 90 degrees about z in 30-degree steps with regrasps
daemon_config: ../../tactusd.yaml
object: ball
seed: 1
sim:
  object_stiffness_n_m: 2000

report:
  rotation_axis: [0, 0, 1]

limits:
  max_time_s: 600
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - set-parameter: {name: measure_compliance, value: 1}
  - acquire: {timeout_s: 30}
  - rotate: {axis: [0, 0, 1], angle_deg: 90, max_step_deg: 30, finger_model: CF, timeout_s: 400}
  - wait: {duration_s: 0.5}
  - release: {timeout_s: 30}
  - wait: {duration_s: 0.5}
