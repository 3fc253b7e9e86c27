# Seed Table 6.5 row 2 (closed loop): about (-1,1,1), max fixed-point 15 deg, 3 bracket iterations (60 deg commanded here). Seed result: 60 deg, singularity during the bracket trajectory calculations.
# Here with the seed's own hand: three fingers (1, 3 and 4; robot 2 out, as
# in most of the seed's trials), the same fixed-point steps (CF), and between
# steps each finger in turn rolls back to its home contact by Lie brackets
# while the other two hold (manipulate.reconfigure: rolling, set below), then
# closes under the slip controller (closed loop). A roll the planner refuses
# in every chart stops the rotation with the ball held: a three-finger hand
# cannot let a finger go to regrasp instead (decision 49).
name: rolling_table6_5_row2_111_step15_three_fingers
description: "three fingers (1, 3, 4): Table 6.5 row 2 (closed loop): about (-1,1,1), max fixed-point 15 deg, 3 bracket iterations (60 deg commanded here)"
daemon_config: ../../tactusd.yaml
object: ball
seed: 1

report:
  rotation_axis: [-0.5773502691896258, 0.5773502691896258, 0.5773502691896258]

limits:
  max_time_s: 20000
  heartbeat_period_s: 0.1
  settle_s: 0.5

steps:
  - enable
  - acquire: {fingers: [1, 3, 4], timeout_s: 30}
  - set-parameter: {name: reconfigure, value: rolling}
  - rotate: {axis: [-0.5773502691896258, 0.5773502691896258, 0.5773502691896258], angle_deg: 60, max_step_deg: 15, finger_model: CF, closed_loop: true, timeout_s: 19000}
  - wait: {duration_s: 1.0}
