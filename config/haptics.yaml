# Fingertip sensing (seed 5.2, C.9) and the slip check (seed 5.3, C.10).
# Format and choices: docs/haptics.md. Values are SI unless the key says
# otherwise (_in, _v, _lbf, ...); the seed's numbers are kept as printed.

# The boards' analog inputs: +-10 V, 16-bit (seed 5.1; Galil DMC-1880).
adc:
  full_scale_v: 10
  bits: 16

# Pad force <-> conditioned voltage. The seed gives no calibration: this is a
# FlexiForce-like choice (docs/haptics.md), to be replaced by a measured one.
# V = sensitivity * (F / 1 N)^exponent up to the amplifier's saturation.
# The simulator generates pad voltages with the same curve (testbed.yaml,
# sim.pads: sensitivity_v, exponent, saturation_v); keep the two equal, or the
# forces read back are not the forces applied (tests/haptics/
# sim_consistency_test.cc checks it). The seed's slip controllers read up to
# 4 V (ball) and 5 V (cube): 5.1 N and 6.6 N on one pad here.
calibration:
  model: power            # or: linear (gain_v_per_n), divider (supply_v, half_force_n)
  sensitivity_v: 1.0      # volts at 1 N
  exponent: 0.85
  saturation_v: 9.0       # or rated_force_n / rated_force_lbf (FlexiForce A201-25: 25 lbf)
# A reading below -fault_below_v is a wiring fault, not a force (the seed
# clamped negative readings to 0, which is kept for small ones).
fault_below_v: 0.5

# Pad centres in the tangent plane at the fingertip's tip: u along the
# fingertip z axis (up), v along its y axis. Seed C.9 (talk2matlab.c), with
# sensor_radius r = 3/16 in: du = (r, r, -r, -r, -r, r),
# dv = (0, -2r, -2r, 0, 2r, 2r). Pads 1, 2 and 6 are the top row (they
# unload at a cube edge, seed 6.3.2). threshold: loaded at or above.
# Each pad's sensing disc (FlexiForce A201: 3/8 in across): the contact fit
# integrates the modelled pressure over it (docs/haptics.md).
pad_radius_in: 0.1875
# The compliant tip's squeeze against a stiff face, h = at_reference (F /
# reference_force)^(2/3) (Hertz), for the contact fit's scale when only two
# pad columns are loaded. The bench's compliant tip on its cube: 10 N over
# 4762 N/m (testbed.yaml: 5000 N/m in series with the cube's 1e5 N/m).
tip_squeeze:
  at_reference_m: 0.0021
  reference_force_n: 10
pads:
  - {u_in:  0.1875, v_in:  0.0,   top_row: true,  threshold_v: 0.05}   # pad 1
  - {u_in:  0.1875, v_in: -0.375, top_row: true,  threshold_v: 0.05}   # pad 2
  - {u_in: -0.1875, v_in: -0.375, top_row: false, threshold_v: 0.05}   # pad 3
  - {u_in: -0.1875, v_in:  0.0,   top_row: false, threshold_v: 0.05}   # pad 4
  - {u_in: -0.1875, v_in:  0.375, top_row: false, threshold_v: 0.05}   # pad 5
  - {u_in:  0.1875, v_in:  0.375, top_row: true,  threshold_v: 0.05}   # pad 6

# Per finger (1..4): dead pads (numbers 1..6) and optional per-pad
# thresholds (thresholds_v: [6 numbers]) overriding the ones above.
fingers:
  - {dead_pads: []}
  - {dead_pads: []}
  - {dead_pads: []}
  - {dead_pads: []}

# Slip check (seed 5.3): move the fingertip by the controller's output along
# its x-axis until |dx| < 0.05 in, joint 6 held.
slip_check:
  tolerance_in: 0.05      # seed 5.3 / slip.c TOL
  max_iterations: 25      # not in the seed (it looped until every finger converged)
  force_input: force      # fed the maximum pad voltage of this read, V
  position_input: x       # fingertip x in the station frame, m (gst[0][3])
  output: dx
  defuzzifier: exact
