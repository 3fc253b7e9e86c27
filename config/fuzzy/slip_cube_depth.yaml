# Slip controller for the cube with the position-difference input (seed
# 6.4.2: "use position difference instead of x -position as an input"): the seed's
# controller (slip_cube.yaml: sets, rules, output) with its station-x input
# replaced by the depth past the expected contact, so that one controller
# closes on the cube's faces and on its edges. Format: docs/fuzzy.md.
#
# Sign convention as slip_cube.yaml: dx > 0 moves the fingertip along its
# own x-axis, into the object; LP squeezes, LN backs off.
name: slip_cube_depth
description: >
  Slip controller for the cube: maximum pad force (V) and the fingertip's
  depth past the expected contact -> change of fingertip position along
  the fingertip x-axis.
aggregation: maximum

inputs:
  # Maximum pad voltage of the finger at the current read (peak_cube[0],
  # span_cube[0] in fuzzy_ctrl.c; seed 5.3: range [0, 5] for the cube).
  # Term names from Fig. 5.9.
  - name: force
    range_v: [0, 5]
    terms:
      - {name: low,  shape: left_shoulder,  peak: 0,    span: 1.25}  # exterior: 1 at and below 0 V, 0 at 1.25 V
      - {name: med,  shape: triangle,       peak: 1.25, span: 2.5}   # interior: 0 at peak -/+ span/2
      - {name: hi,   shape: triangle,       peak: 2.5,  span: 2.5}
      - {name: xhi,  shape: triangle,       peak: 3.75, span: 2.5}
      - {name: xxhi, shape: right_shoulder, peak: 5,    span: 1.25}  # exterior: 0 at 3.75 V, 1 at and above 5 V
  # Depth of the fingertip past the expected contact, along the line of
  # centres: r_s + r_f - |F - c| (r_s the centre-to-surface distance of the
  # grasp: the half width on a face, 4.066 in on an edge; c the object's
  # expected centre). The seed's station-x range shifted to the face's
  # contact (station x 30.125 in): seed x [29, 31] in is depth
  # [-1.125, 0.875] in, so on a face at the acquisition this controller is
  # the seed's; on an edge, after a translation or a turned finger it still
  # measures how far the tip is in, where station x does not (seed 6.4.2).
  - name: depth
    range_in: [-1.125, 0.875]
    evenly_spaced: [small, med, large, xl, xxl]

outputs:
  # Change of fingertip position along its x-axis (peak_cube[2], span_cube[2]).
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
