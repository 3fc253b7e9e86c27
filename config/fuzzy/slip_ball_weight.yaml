# The seed's ball controller (slip_ball.yaml) with the object's weight as a
# third input (seed 6.4.2: "by including the object's weight and compliance
# as inputs, the controller could deal with a broader class of objects").
# For a light object (at most 0.5 kg) it is slip_ball.yaml exactly: every
# rule of that table with "weight is light", whose membership is 1 there,
# and the heavy rules do not fire. For a heavy one (3 kg and more) the same
# table moved one force term along: each answer needs one term more pad
# force, so the closing settles on a firmer grip. Between the two they
# blend. The weight is what the daemon is told (tactusd.yaml
# acquire.object_mass_kg, or set-parameter object_mass_kg), in newtons.
name: slip_ball_weight
description: >
  Slip controller for the ball with the object's weight: maximum pad force
  (V), fingertip station-frame x and the object's weight (N) -> change of
  fingertip position along the fingertip x-axis.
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
  # Fingertip x in the station frame. Built from the range only, as the
  # seed's software did for this input (08/11/06): peaks 28, 28.75, 29.5,
  # 30.25, 31 in; spans range/4 = 0.75 in at the ends, range/2 = 1.5 in inside.
  # Fig. 5.9 names the terms small, med, large, x1, xx1 (read here as xl, xxl).
  - name: x
    range_in: [28, 31]        # seed range_ball = {28, 31} in
    evenly_spaced: [small, med, large, xl, xxl]
  - name: weight
    range_n: [0, 40]
    terms:
      - {name: light, shape: left_shoulder,  peak: 4.905, span: 24.525}   # 1 to 0.5 kg, 0 at 3 kg
      - {name: heavy, shape: right_shoulder, peak: 29.43, span: 24.525}   # 0 to 0.5 kg, 1 from 3 kg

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
rules:
  - {if: {force: low, x: small, weight: light}, then: {dx: LP}}
  - {if: {force: med, x: small, weight: light}, then: {dx: LP}}
  - {if: {force: hi, x: small, weight: light}, then: {dx: LP}}
  - {if: {force: xhi, x: small, weight: light}, then: {dx: P}}
  - {if: {force: xxhi, x: small, weight: light}, then: {dx: Z}}
  - {if: {force: low, x: med, weight: light}, then: {dx: LP}}
  - {if: {force: med, x: med, weight: light}, then: {dx: LP}}
  - {if: {force: hi, x: med, weight: light}, then: {dx: P}}
  - {if: {force: xhi, x: med, weight: light}, then: {dx: Z}}
  - {if: {force: xxhi, x: med, weight: light}, then: {dx: N}}
  - {if: {force: low, x: large, weight: light}, then: {dx: LP}}
  - {if: {force: med, x: large, weight: light}, then: {dx: P}}
  - {if: {force: hi, x: large, weight: light}, then: {dx: Z}}
  - {if: {force: xhi, x: large, weight: light}, then: {dx: N}}
  - {if: {force: xxhi, x: large, weight: light}, then: {dx: LN}}
  - {if: {force: low, x: xl, weight: light}, then: {dx: P}}
  - {if: {force: med, x: xl, weight: light}, then: {dx: Z}}
  - {if: {force: hi, x: xl, weight: light}, then: {dx: N}}
  - {if: {force: xhi, x: xl, weight: light}, then: {dx: LN}}
  - {if: {force: xxhi, x: xl, weight: light}, then: {dx: LN}}
  - {if: {force: low, x: xxl, weight: light}, then: {dx: Z}}
  - {if: {force: med, x: xxl, weight: light}, then: {dx: N}}
  - {if: {force: hi, x: xxl, weight: light}, then: {dx: LN}}
  - {if: {force: xhi, x: xxl, weight: light}, then: {dx: LN}}
  - {if: {force: xxhi, x: xxl, weight: light}, then: {dx: LN}}
  - {if: {force: low, x: small, weight: heavy}, then: {dx: LP}}
  - {if: {force: med, x: small, weight: heavy}, then: {dx: LP}}
  - {if: {force: hi, x: small, weight: heavy}, then: {dx: LP}}
  - {if: {force: xhi, x: small, weight: heavy}, then: {dx: LP}}
  - {if: {force: xxhi, x: small, weight: heavy}, then: {dx: P}}
  - {if: {force: low, x: med, weight: heavy}, then: {dx: LP}}
  - {if: {force: med, x: med, weight: heavy}, then: {dx: LP}}
  - {if: {force: hi, x: med, weight: heavy}, then: {dx: LP}}
  - {if: {force: xhi, x: med, weight: heavy}, then: {dx: P}}
  - {if: {force: xxhi, x: med, weight: heavy}, then: {dx: Z}}
  - {if: {force: low, x: large, weight: heavy}, then: {dx: LP}}
  - {if: {force: med, x: large, weight: heavy}, then: {dx: LP}}
  - {if: {force: hi, x: large, weight: heavy}, then: {dx: P}}
  - {if: {force: xhi, x: large, weight: heavy}, then: {dx: Z}}
  - {if: {force: xxhi, x: large, weight: heavy}, then: {dx: N}}
  - {if: {force: low, x: xl, weight: heavy}, then: {dx: LP}}
  - {if: {force: med, x: xl, weight: heavy}, then: {dx: P}}
  - {if: {force: hi, x: xl, weight: heavy}, then: {dx: Z}}
  - {if: {force: xhi, x: xl, weight: heavy}, then: {dx: N}}
  - {if: {force: xxhi, x: xl, weight: heavy}, then: {dx: LN}}
  - {if: {force: low, x: xxl, weight: heavy}, then: {dx: LP}}
  - {if: {force: med, x: xxl, weight: heavy}, then: {dx: Z}}
  - {if: {force: hi, x: xxl, weight: heavy}, then: {dx: N}}
  - {if: {force: xhi, x: xxl, weight: heavy}, then: {dx: LN}}
  - {if: {force: xxhi, x: xxl, weight: heavy}, then: {dx: LN}}

seed_defuzzifier:
  binding_weights: {force: 1.5}
