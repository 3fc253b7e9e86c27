# The tactus bench: four PUMA 560 fingers around a platform (seed 5.1).
# Values are SI unless a key says otherwise: a length `x` may be written
# `x_m` or `x_in`, an angle `x_rad` or `x_deg`. The seed's own numbers are
# kept in inches here, as printed, and converted when the file is loaded.

model:
  urdf: ../models/puma560.urdf   # relative to this file
  base_link: station             # the arm's station frame S
  tip_link: fingertip            # the fingertip frame f

# Station poses g_PS_i in the palm frame P (seed 5.1, printed in inches).
stations:
  - name: arm1
    rotation: [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    position_in: [47, 14, 0]
  - name: arm2
    rotation: [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]
    position_in: [47, 80, 0]
  - name: arm3
    rotation: [[-1, 0, 0], [0, -1, 0], [0, 0, 1]]
    position_in: [80, 47, 0]
  - name: arm4
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    position_in: [14, 47, 0]

# Fingertip balls (seed 5.1): the compliant ones with sensors were ~2.75 in in
# diameter, the smaller compliant ones ~2.2 in. Finger centre F = f - r_f x (5.4).
fingers:
  - tip_radius_in: 1.375   # 2.75 in diameter
  - tip_radius_in: 1.375
  - tip_radius_in: 1.375
  - tip_radius_in: 1.375

# Wrist coupling, joint radians per motor radian (seed 5.1.1).
wrist_coupling:
  c45: -0.014
  c46: -0.013
  c56: -0.181

# Encoders. The seed's puma.h (RAD2COUNT*) is not printed, so these are a
# reasoned choice, to be replaced by a calibration of real arms:
# 250-line incremental encoders read in quadrature (1000 counts per motor
# revolution) behind the gear ratios of Armstrong, Khatib and Burdick (1986),
# as tabulated by Corke and Armstrong-Helouvry (1994).
encoders:
  counts_per_motor_rev: 1000
  gear_ratio: [62.6111, 107.815, 53.7063, 76.0364, 71.923, 76.686]
  sign: [1, 1, 1, 1, 1, 1]
  zero_counts: [0, 0, 0, 0, 0, 0]   # homing offsets (seed 3.7 calibration)

# Inverse kinematics thresholds (dimensionless sines; see inverse_kinematics.h).
ik:
  shoulder_singular_sine: 0.01
  elbow_singular_sine: 0.01
  wrist_singular_sine: 0.01
  max_joint_step_deg: 30   # continuity guard against "flip" solutions (seed 6.4.4)

# Acquisition poses of the fingertip in each station frame (seed C.8), R = I.
# Each names the object's nominal resting centre (palm frame; the sim's
# objects below rest there) and the distance from that centre to the surface
# the fingers close on, for the slip controller's depth input (docs/fuzzy.md).
# The stations are 33 in from the centre (seed 5.1), so a fingertip touches
# at station x = 33 in - surface distance (f is the tip's front, seed 5.4).
acquisition:
  ball:
    fingertip_in: [28, 0, 8.5]      # [seed C.8]; touches at 28.75 in
    centre_in: [47, 47, 8.5]
    surface_distance_in: 4.25       # r_o [seed C.1]
  cube:
    fingertip_in: [29, 0, 8.5]      # [seed C.8]; touches a face at 30.125 in
    centre_in: [47, 47, 8.5]
    surface_distance_in: 2.875      # half width a [seed C.1]
  cube_edge:                        # the cube turned 45 deg, grasped on its vertical edges (seed 6.1.2)
    object: cube
    fingertip_in: [27.8, 0, 8.5]    # [choice] 1.13 in outside the edge, as the face pose is outside the face
    centre_in: [47, 47, 8.5]
    surface_distance_in: 4.066      # a sqrt(2) [seed C.1: "4.066 to an edge"]

# ---------------------------------------------------------------------------
# Simulated test bed (tactus::sim, docs/sim.md). The kinematics loader ignores
# this section. Every value the seed does not give says where it comes from:
#   [seed x.y]  the dissertation;  [AKB86] Armstrong, Khatib and Burdick,
#   "The explicit dynamic model and inertial parameters of the PUMA 560 arm",
#   ICRA 1986;  [CAH94] Corke and Armstrong-Helouvry, "A search for consensus
#   among model parameters reported for the PUMA 560 robot", ICRA 1994 (as
#   tabulated in Corke's Robotics Toolbox, mdl_puma560);  [Galil] the
#   DMC-18x0/2x00 user manuals;  [choice] a reasoned choice, reason beside it.
sim:
  sample_time_us: 1000        # [Galil] TM default, 1 kHz servo sample
  physics_substeps: 1         # ODE steps per servo sample
  arm_dynamics: reduced       # reduced | full (docs/sim.md "Arm dynamics")
  gravity_m_s2: [0, 0, -9.81]
  initial_joints_deg: [0, 0, 0, 0, 0, 0]   # every arm at the seed's zero pose

  ode:
    stepper: quick            # quick (dWorldQuickStep) | exact (dWorldStep)
    quick_iterations: 30      # [choice] enough for the full-dynamics chains
    full_quick_iterations: 80 # [choice] full mode: 24 hinged links
    erp: 0.2                  # joint error reduction (full-dynamics hinges)
    cfm: 1.0e-9               # joint constraint mixing (double precision ODE)
    contact_surface_layer_m: 0.0
    max_contacts_per_pair: 4

  # Board wiring, 1-based as the seed numbers it. Same content and format as
  # the board layer's config/boards.yaml (C.9 channel map); when the board
  # branch is merged the two must stay identical (docs/sim.md).
  wiring:
    - axes:   [[1, 1], [1, 4], [2, 1], [2, 4], [3, 1], [3, 4], [4, 1], [4, 4]]
      analog: [[1, 1], [1, 2], [2, 1], [2, 2], [3, 1], [3, 2], [4, 1], [4, 2]]
    - axes:   [[1, 2], [1, 5], [2, 2], [2, 5], [3, 2], [3, 5], [4, 2], [4, 5]]
      analog: [[1, 3], [1, 4], [2, 3], [2, 4], [3, 3], [3, 4], [4, 3], [4, 4]]
    - axes:   [[1, 3], [1, 6], [2, 3], [2, 6], [3, 3], [3, 6], [4, 3], [4, 6]]
      analog: [[1, 5], [1, 6], [2, 5], [2, 6], [3, 5], [3, 6], [4, 5], [4, 6]]

  # Link inertials, links 1..6, [AKB86] masses, centres of mass and principal
  # inertias (kg, m, kg m^2), mapped from AKB86's modified-DH link frames to
  # this model's zero pose (upper arm along +x, forearm hanging along -z,
  # finger along +x). Offsets of <= 16 mm across the link, whose sign depends
  # on that frame mapping, are dropped (< 2 % of any gravity torque).
  # com_from: the point the offset is measured from (shoulder | elbow | wrist),
  # com_offset_m in station axes at zero. inertia_kg_m2: [Ixx, Iyy, Izz] about
  # the centre of mass, station axes at zero.
  links:
    - mass_kg: 1.0            # [AKB86] gives none (m1 does not enter tau1); a
      com_from: base          # mass on the joint-1 axis is inert, ODE needs > 0
      com_offset_m: [0, 0, 0.5]
      inertia_kg_m2: [0.35, 0.35, 0.35]   # Izz 0.35 [AKB86]; Ixx, Iyy unused
    - mass_kg: 17.4           # upper arm [AKB86]
      com_from: shoulder
      com_offset_m: [0.068, 0, 0]
      inertia_kg_m2: [0.13, 0.539, 0.524]
    - mass_kg: 4.8            # forearm [AKB86]
      com_from: elbow
      com_offset_m: [0, 0, -0.070]
      inertia_kg_m2: [0.066, 0.066, 0.0125]
    - mass_kg: 0.82           # [AKB86]
      com_from: wrist
      com_offset_m: [0, 0, 0.019]
      inertia_kg_m2: [1.8e-3, 1.8e-3, 1.3e-3]
    - mass_kg: 0.34           # [AKB86]
      com_from: wrist
      com_offset_m: [0, 0, 0]
      inertia_kg_m2: [0.3e-3, 0.4e-3, 0.3e-3]
    - mass_kg: 0.09           # flange [AKB86]; the finger is added below
      com_from: wrist
      com_offset_m: [0.032, 0, 0]
      inertia_kg_m2: [0.04e-3, 0.15e-3, 0.15e-3]

  # Motors, joints 1..6, motor-shaft values. Rotor inertia, viscous and
  # Coulomb friction [CAH94] (Coulomb: mean of the printed + and - values,
  # 0.395/0.435, 0.126/0.071, 0.132/0.105, 11.2/16.9e-3, 9.26/14.5e-3,
  # 3.96/10.5e-3 N m). Gear ratios are the encoders' above ([CAH94] |G|).
  # torque_per_volt: [choice] amplifier transconductance times motor torque
  # constant, 0.2 N m/V (large motors) and 0.075 N m/V (wrist motors): about
  # 1 A/V current amplifiers and the 0.2 / 0.07 N m/A order of the PUMA's
  # torque constants; gives 125, 216, 107, 57, 54, 58 N m at the joints for
  # 10 V. To be replaced by a measurement of the seed's amplifiers.
  motors:
    rotor_inertia_kg_m2: [200e-6, 200e-6, 200e-6, 33e-6, 33e-6, 33e-6]
    viscous_nm_s_rad:    [1.48e-3, 0.817e-3, 1.38e-3, 71.2e-6, 82.6e-6, 36.7e-6]
    coulomb_nm:          [0.415, 0.0985, 0.1185, 14.05e-3, 11.88e-3, 7.23e-3]
    torque_per_volt_nm_v: [0.2, 0.2, 0.2, 0.075, 0.075, 0.075]

  # Servo filter per joint, Galil units [Galil]: u = (20/65536 V) * (4 KP e +
  # 4 KD (e - e_prev) + KI/2 * sum e), e in counts. [choice] KP, KD place each
  # joint's closed loop near 15 Hz with damping 0.7 for the joint-scale
  # inertia (rotor G^2 Jm + links at the acquisition pose), KI has its corner
  # a decade lower; docs/sim.md has the arithmetic. ER, OE, TL, IL: Galil
  # defaults except OE on, so that a blocked joint switches off (seed 6.1.2).
  servo:
    kp: [174, 86, 74, 21, 21, 21]
    kd: [2600, 1280, 1090, 312, 314, 307]
    ki: [13, 6.5, 5.5, 1.6, 1.6, 1.6]
    integrator_limit_v: 9.998
    torque_limit_v: 9.998
    error_limit_counts: 16384
    off_on_error: true

  # Fingertips. Material is per finger type; `finger_type` picks one for all
  # four fingers. Contact stiffness and damping become ODE's soft ERP/CFM
  # (docs/sim.md). spin_friction_m: ODE rhoN, torsional friction torque per
  # newton of normal force, the soft-finger model (seed 3.9, 6.1.1).
  finger_type: compliant
  finger_assembly_mass_kg: 0.1   # [choice] 6 in rod, dowel and ball, lumped at the ball centre
  # Reduced mode: the tip ball is a dynamic body on a spring-damper mount to
  # the kinematic arm (docs/sim.md). [choice] Stiffness of a 6 in, 1/2 in
  # aluminium rod in bending, 3EI/L^3 = 7.6e4 N/m; damping about critical for
  # the 0.1 kg assembly.
  finger_mount_stiffness_n_m: 75000
  finger_mount_damping_n_s_m: 170
  finger_types:
    compliant:                   # pliable rubber ball [seed 5.1]
      stiffness_n_m: 5000        # [choice] ~2 mm squeeze at 10 N, several pads load
      damping_n_s_m: 30          # [choice] about critical for a 0.3 kg ball
      mu: 1.0                    # [choice] rubber
      spin_friction_m: 0.004     # [choice] ~0.6 mu a for a ~7 mm contact radius
      rolling_friction_m: 0.0
    rigid:                       # foam-filled racquet ball [seed 5.1]
      stiffness_n_m: 100000      # [choice] ~0.1 mm at 10 N
      damping_n_s_m: 300
      mu: 0.8
      spin_friction_m: 0.0       # point contact with friction (PCwF)
      rolling_friction_m: 0.0

  # Objects. `object` picks the one placed on the bench; each sits on its own
  # support at the platform centre (47, 47) in [seed 5.1]. Ball centre
  # height: [seed C.8] closes the fingers at z = 8.5 in and lifts 5 in (13.5
  # in); [seed C.9] uses 9 + r_o = 13.25 in for the lifted ball. Chosen: the
  # ball rests at 8.5 in, where C.8's fingers close, so it is held at 13.5 in
  # after the lift; C.9's value is 0.25 in lower. The cube's acquisition is at
  # 8.5 in too [seed C.8], so its centre rests there.
  object: ball
  objects:
    ball:
      shape: sphere
      radius_in: 4.25            # [seed C.1] r_o = 4.25
      mass_kg: 0.3               # [choice] a hollow 8.5 in rubber playground ball
      centre_in: [47, 47, 8.5]   # see above
      stiffness_n_m: 20000       # [choice] inflated ball, stiffer than the fingertip
      damping_n_s_m: 40
      mu: 1.0                    # [choice] rubber
      rolling_friction_m: 0.002  # [choice] so that it settles in its stand
      support: tripod
    cube:
      shape: box
      half_width_in: 2.875       # [seed C.1] 2.875 on a face (4.066 to an edge)
      mass_kg: 0.25              # [choice] a 5.75 in foam or wooden-frame cube
      centre_in: [47, 47, 8.5]
      stiffness_n_m: 100000      # [choice] rigid
      damping_n_s_m: 300
      mu: 0.6                    # [choice]
      rolling_friction_m: 0.0
      support: pedestal

  # Supports, static (bolted to the platform). [choice] The seed shows the
  # ball "somewhat fixed in its stand" (6.1.2) and gives no shape: a post
  # with three seat balls on a circle holds it like a cup; the cube "is free
  # to slide" on a flat pedestal. Both tops sit under the object's centre.
  supports:
    tripod:
      seat_radius_in: 0.5
      seat_circle_radius_in: 2.5
      post_half_width_in: 1.0
      mu: 0.8
    pedestal:
      half_width_in: 3.0
      mu: 0.4
  platform_mu: 0.5            # [choice] painted plywood platform [seed 5.1]

  # Fingertip pads (docs/sim.md "Pads"). Geometry [seed C.9]: circles of
  # radius 3/16 in (FlexiForce A201 sensing area), centres at u = +-3/16 in,
  # v in {-3/8, 0, 3/8} in; pads 1, 2, 6 are the top row. Curve: [choice]
  # FlexiForce-like, V = s F^p below saturation: conductance nearly linear in
  # force through an inverting amplifier, slightly sub-linear as measured for
  # the A201; 4 V (the top of the seed's ball force range) at ~5 N per pad.
  # patch_reference_force_n: where the patch's Hertz-scaled depth equals
  # ODE's linear penetration (docs/sim.md "Pads").
  pads:
    pad_radius_in: 0.1875
    du_in: [0.1875, 0.1875, -0.1875, -0.1875, -0.1875, 0.1875]
    dv_in: [0, -0.375, -0.375, 0, 0.375, 0.375]
    sensitivity_v: 1.0          # volts at 1 N
    exponent: 0.85
    saturation_v: 9.0           # amplifier rail below the ADC's 10 V
    noise_sigma_v: 0.002        # [choice] white noise per sample
    adc_range_v: 10.0           # [seed 5.1] +-10 V
    adc_bits: 16                # [seed 5.1] 16-bit
    patch_reference_force_n: 10

  # Pad truth profiles (docs/sim.md "Pad truth profiles"): what the real
  # pads do that the controller's pad model (config/haptics.yaml) does not.
  # `nominal` (built in, all zero) is the sensor curve above as it is. Values
  # from the FlexiForce A201 data sheet (Tekscan): sensor-to-sensor variation
  # up to +-40 % (taken as 3 sigma), hysteresis < 4.5 % of full scale, drift
  # < 5 % per logarithmic time scale, linearity < +-3 % (the sensor curve's
  # exponent already bends it); offsets: an op-amp stage's few mV to tens of
  # mV; cross-talk: [choice] 5 % through the shared rubber skin.
  pad_profile: nominal
  pad_profiles:
    realistic:
      gain_spread: 0.13          # sigma of each pad's gain: +-40 % at 3 sigma
      offset_spread_v: 0.01      # sigma of each pad's offset [V]
      hysteresis: 0.045          # unloading reads high by 4.5 % of the recent peak
      hysteresis_time_s: 5
      creep_per_decade: 0.05     # +5 % per decade under a steady load
      creep_time_s: 1
      crosstalk: 0.05
    realistic_dead_pad:          # the same, and pad 4 of finger 2 reads nothing, pad 1 of finger 3 rails
      gain_spread: 0.13
      offset_spread_v: 0.01
      hysteresis: 0.045
      hysteresis_time_s: 5
      creep_per_decade: 0.05
      creep_time_s: 1
      crosstalk: 0.05
      dead_pads: [[2, 4]]
      saturated_pads: [[3, 1]]

  # Static fixtures (boxes bolted to the platform), for test jigs and other
  # benches: {centre_m|_in: [x, y, z], half_extents_m|_in: [x, y, z], mu}.
  fixtures: []

  # Arm links collide with the object, its support, the platform, the
  # fixtures and the other arms, through the URDF's <collision> shapes (the
  # visual meshes' convex hulls; docs/sim.md "Link collisions"). false: only
  # the tip balls collide, as before link collisions existed.
  link_collisions: true
  link_material:               # [choice] painted cast aluminium and steel
    stiffness_n_m: 1.0e5       # as the rigid tip: a stiff, slightly padded contact
    damping_n_s_m: 300
    mu: 0.3
