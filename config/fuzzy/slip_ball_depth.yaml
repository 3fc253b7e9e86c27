# Slip controller for the ball with the position-difference input (seed
# 6.4.2: "use position difference instead of x -position as an input"): the seed's
# controller (slip_ball.yaml: sets, rules, output) with its station-x input
# replaced by the depth past the expected contact. Format: docs/fuzzy.md.
#
# Sign convention as slip_ball.yaml: dx > 0 moves the fingertip along its
# own x-axis, into the object; LP squeezes, LN backs off.
name: slip_ball_depth
description: >
  Slip controller for the ball: maximum pad force (V) and the fingertip's
  depth past the expected contact -> change of fingertip position along
  the fingertip x-axis.
aggregation: maximum

inputs:
  # Maximum pad voltage of the finger at the current read (peak_ball[0],
  # span_ball[0] in fuzzy_ctrl.c). Term names from Fig. 5.9.
  - name: force
    range_v: [0, 4]
    terms:
      - {name: low,  shape: left_shoulder,  peak: 0, span: 1}   # exterior: 1 at and below 0 V, 0 at 1 V
      - {name: med,  shape: triangle,       peak: 1, span: 2}   # interior: 0 at peak -/+ span/2
      - {name: hi,   shape: triangle,       peak: 2, span: 2}
      - {name: xhi,  shape: triangle,       peak: 3, span: 2}
      - {name: xxhi, shape: right_shoulder, peak: 4, span: 1}   # exterior: 0 at 3 V, 1 at and above 4 V
  # Depth of the fingertip past the expected contact, along the line of
  # centres: r_o + r_f - |F - c| (c the ball's expected centre). The seed's
  # station-x range shifted to the ball's contact (station x 28.75 in):
  # seed x [28, 31] in is depth [-0.75, 2.25] in, so at the acquisition
  # this controller is the seed's; after a translation or with a finger
  # turned about the ball it still measures how far the tip is in, where
  # station x does not (seed 6.4.2).
  - name: depth
    range_in: [-0.75, 2.25]
    evenly_spaced: [small, med, large, xl, xxl]

outputs:
  # Change of fingertip position along its x-axis (peak_ball[2], span_ball[2]).
  - name: dx
    range_in: [-1, 1]
    terms:
      - {name: LN, shape: left_shoulder,  peak: -1,   span: 0.5}
      - {name: N,  shape: triangle,       peak: -0.5, span: 1}
      - {name: Z,  shape: triangle,       peak: 0,    span: 1}
      - {name: P,  shape: triangle,       peak: 0.5,  span: 1}
      - {name: LP, shape: right_shoulder, peak: 1,    span: 0.5}

# The 25 rules of fuzzy_ctrl.c, rules[i] = {force, x, dx} with 0..4 =
# LN, N, Z, P, LP; one row per x term, one column per force term, in the
# code's order (force varies fastest).
rule_table:
  rows: depth
  columns: force
  output: dx
  cells:
    #      low  med  hi  xhi  xxhi
    small: [LP, LP,  LP, P,   Z ]
    med:   [LP, LP,  P,  Z,   N ]
    large: [LP, P,   Z,  N,   LN]
    xl:    [P,  Z,   N,  LN,  LN]
    xxl:   [Z,  N,   LN, LN,  LN]

# Seed defuzzifier only (--defuzzifier seed): a rule's area is multiplied by
# 1.5 when the force membership is the rule's binding minimum
# (fuzzy_ctrl.c: `if (implication == mu_force)`, revision 08/14/06 "start
# with a weight of 1.5"; seed 6.4.2: "no better than the original"). The
# printed declaration reads `wgt = 1.0`, i.e. the unweighted original; set
# 1.0 here to run that one. The exact centroid ignores it.
seed_defuzzifier:
  binding_weights: {force: 1.5}
