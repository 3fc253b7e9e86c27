# Manipulation plans (seed 5.7, 5.12, 6.1, 6.2): sampling, speeds,
# the default ball grasp, and the release checks. SI unless a key says
# otherwise (x_m / x_in, x_rad / x_deg). See docs/manipulation.md.

sampling:
  sample_period_s: 0.001          # the contour streamer's 1 ms (TM 1000 us); DT n gives 2^n ms
  object_angular_speed_deg_s: 3.0 # fixed-point rotation speed of the object (30 deg in 10 s)
  object_linear_speed_m_s: 0.01   # fixed-point translation speed
  # |omega_x|, |omega_y| of a rolling finger during reconfiguration, at most:
  # the planner slows it where a joint would pass 0.9 rad/s (reconfiguration:
  # limit_joint_speed). On the 15 deg move along the ball that limit takes over
  # at about 0.5 rad/s (0.25: 679 s on the arm; 0.5: 521 s; 1.0: 521 s).
  rolling_speed_rad_s: 0.5
  hold_theta6: true               # PCwF/SF redundancy: joint 6 held (seed 5.2)
  # PCwF/SF fixed-point plans: the finger turns with the object at the contact
  # (no rolling; PCwF keeps its spin free, SF holds like CF). false: the seed's
  # least-norm orientation, which rolls the ball along (docs/results.md).
  fixed_point_no_rolling: true

# The seed's ball grasp (C.1, 5.12, Table 6.3) used by the CLI.
ball:
  radius_in: 4.25                 # seed C.1
  centre_in: [47, 47, 12.6]       # platform centre; height of the 5.12 fingertip pose
  squeeze_in: 0.75                # 5.12: fingertip x = 29.5 in vs 33 - 4.25 = 28.75 in at rigid contact

# SUPCI for reconfiguration (the sphere systems' parameters come from the bench:
# r_f from config/testbed.yaml, r_o from the grasp).
reconfiguration:
  tolerance: 1.0e-4               # state norm (all rad on the ball)
  # Each pass aims at most this far (state norm): long passes need large
  # bracket flows (eps = h^(1/3)) whose higher-order error grows faster than
  # the distance; 0.05 rad took fewest passes and least rolling for the 15 deg
  # move of seed 6.4.3 (0.03: 25 passes, 124 rad; 0.08: 24, 149 rad; 0.13:
  # diverges; none: leaves the chart). docs/manipulation.md.
  critical_distance: 0.05
  max_iterations: 40
  # Backward P. Hall coordinates: exact (constant v: h(1) are the coordinates
  # of exp(sum v_i B_i), microseconds) or rk4 (h_steps steps, the old path).
  h_integration: exact
  h_steps: 50                     # RK4 steps of dh/dt = Q(h) v per pass (rk4 only)
  # RK4 step [rad of rolling at unit speed] when SUPCI simulates a pass, and
  # the largest step when a plan rolls between samples on a cube face (one
  # step per 256 ms sample at 0.5 rad/s; on the ball the sampler rolls in
  # closed form, contact::SphereRollOneInput). 0.2 landed the 15 deg move on
  # the same final contact as 1e-3 to 4e-8 rad (4.53e-6 vs 4.57e-6 rad from
  # the target; 0.3: 4.34e-6).
  flow_step_s: 0.2
  # What makes a move along the ball executable on finger 1's wrist
  # (docs/manipulation.md, "What the arm can execute"). The seed's method is
  # sub_moves 1, limit_joint_speed false (`tactus manip reconfigure --seed`):
  # it fails the 15 deg move at the wrist (joint 4 to its -170 deg limit).
  sub_moves: 27                   # eps = (h/n)^(1/3): 27 sub-moves shrink each flow 3x
  # Re-plan a refused roll (from a measured grasp, in the daemon) with the
  # ball's chart turned by these angles about the rolling finger's contact
  # before falling back to a regrasp: omega_x, omega_y are taken in the chart's
  # frames, so SUPCI's path on the ball, and whether it takes the wrist near a
  # singularity, depends on the chart (a plan costs ~5 ms). The three-finger
  # Table 6.5 row 2 needs -90 for finger 4 (0, +-45 and 90 stall at the wrist).
  retry_chart_turns_deg: [45, -45, 90, -90, 135, -135, 180]
  # Passes for every sub-move but the last (0: each steered to the tolerance).
  # The waypoints are absolute, so the next sub-move's pass corrects what one
  # pass left; a correction pass rolls nearly as far as a full one (eps ~ h^(1/3)).
  # 1: 30 passes and 147 rad of rolling for the 15 deg move instead of 108 and 354.
  intermediate_passes: 1
  finger_return: 1.0              # 1: (u_f, v_f, psi) back where they were (the seed)
  limit_joint_speed: true         # slow the rolling where a joint would pass 0.9 x the limit
  speed_fraction: 0.9
  mirror_brackets: false          # mirrored sequences drive joint 5 into its -10 deg limit here
  # How the plan is sampled for the streamer (docs/manipulation.md, "Sampling
  # for the streamer"): every 256 ms, the seed's DT 8 (6.4.3), streamed with
  # that DT. Samples end at every segment switch; the finger centre on the
  # straight line between two samples' joints stays within the interpolation
  # error of the rolled path; the samples at switches and at the ends are slow
  # enough for the joints to turn or stop within one segment at the
  # acceleration (0.9 x the streamer's ~4 rad/s^2, config/tactusd.yaml).
  sample_period_s: 0.256
  max_interpolation_error_in: 0.02   # 0.5 mm
  max_joint_accel_rad_s2: 3.6
  single_branch_ik: true          # IK of the previous sample's branch only (falls back to all 8)
  single_branch_min_sine: 0.05
  max_samples: 2000000
  # Rolling on the cube's edges (docs/manipulation.md "Rolling on an edge";
  # the seed's 6.3.1 rolled on the edges of a cube grasped with compliant
  # tips and gives no radius). The planner rounds the edge to edge_radius:
  # [choice] 0.02 in (0.5 mm): ODE's box edge is sharp and the fields tend to
  # the sharp edge's hinge as the radius shrinks (the hinge rate is off by
  # rho/(r_f + rho) = 1.4 %). A roll is refused if its contact comes within
  # edge_face_margin_deg of a face (the faces are at +-45 deg from the
  # bisector) or within edge_end_margin of a corner.
  edge_radius_in: 0.02
  # straight: the straight roll back toward home, as a staircase of the two
  # rolling inputs (on a sharp edge Lie brackets reach nothing more);
  # supci: SUPCI to the same end, through bracket excursions.
  edge_planner: straight
  # 20: phi within +-25 deg. Each roll that turns a finger back to its home
  # orientation hinges it about the edge by the step, so phi grows by the
  # step every round (10, 20, 30 deg in 10-degree steps); past ~25 deg the
  # contact normals are too far off the fingers' axes and the hand loses the
  # cube (40 deg in 10-degree steps: 0/10). Refused, the rotation stops with
  # the cube held (on edges a regrasp drops it).
  edge_face_margin_deg: 20
  edge_end_margin_in: 0.5

checks:
  max_joint_speed_rad_s: 1.0      # per joint, |dq|/dt between samples
  shoulder_margin_sine: 0.05      # IK branch indicators (inverse_kinematics.h): about 2.9 deg
  elbow_margin_sine: 0.05
  wrist_margin_sine: 0.05
  min_arm_clearance_in: 0.5       # between any two parts of different arms
  min_object_clearance_in: 0.0    # arm links other than the tip ball vs a ball object
  # Capsule radii of the arm model (manipulation.h, ArmGeometry). The PUMA 560's
  # column is ~8 in across, the upper arm ~6 in deep and the forearm ~4 in
  # (Unimation PUMA 560 outline drawings, approximate); the finger is a 1 in rod.
  column_radius_in: 4.0
  upper_arm_radius_in: 3.0
  elbow_radius_in: 2.75
  forearm_radius_in: 2.0
  finger_radius_in: 0.5
  # The bench's furniture the arms must clear (docs/manipulation.md "Checks
  # before release"): axis-aligned boxes in the palm frame, the planner's own
  # model of them (the simulator builds its own from testbed.yaml). Links keep
  # min_fixture_clearance from them and from the platform plane, tip balls stay
  # out of them. `under`: the object the piece stands under (ball | cube | any).
  min_fixture_clearance_in: 0.25
  platform_z_in: 0
  fixtures:
    - name: ball stand            # three 0.5 in seats on a 2.5 in circle (top 4.96 in) over a post
      under: ball
      centre_in: [47, 47, 2.48]
      half_extents_in: [3.0, 3.0, 2.48]
    - name: cube pedestal         # 6 in square, up to the resting cube's bottom (5.625 in)
      under: cube
      centre_in: [47, 47, 2.8125]
      half_extents_in: [3.0, 3.0, 2.8125]

# Face switching on the held cube (seed 5.9, 6.3.2; docs/manipulation.md "Face
# switching on the cube"): one finger goes from its face to the next one over
# the edge between them, the others holding. The seed gives no distances or
# speeds for it; these are choices, reasons beside them.
face_switch:
  cube_half_width_in: 2.875       # seed C.1 (what the planner believes; the simulated cube is testbed.yaml's)
  retract_in: 1                   # place: back off along the face normal, as a regrasp does
  approach: slide                 # to the edge: slide (orientation held; the pads see the edge, seed 6.3.2) | roll (pure rolling; they cannot: docs/manipulation.md)
  start_from_edge_in: 0.25        # place: start this short of the edge (rolling all 2.875 in from the face centre would turn the tip 120 deg)
  edge_margin_in: 0.04            # approach roll: the contact meets the edge this far below the tip point
  overshoot_in: 0.2               # the approach runs this far past the nominal edge, on the unfolded face; the pads stop it first
  roll_on_new_face_in: 0.1        # after the pivot, roll this far on the new face (at yaw -11.5 finger 3's joint 4 was within 4 deg of its -170 deg limit after it)
  rolling_speed_m_s: 0.0025       # finger-centre speed while rolling (mean; 0.25 in in 2.5 s)
  pivot_rate_deg_s: 1.5           # turning over the edge (mean; 90 deg in 60 s): joints 4 and 6 swing ~150 deg near the wrist singularity on the way
  move_speed_m_s: 0.02            # place: the free moves
  min_leg_s: 0.5                  # no leg shorter than this
  # Place: turn the finger this much about the edge-ward direction, so its axis
  # does not sweep through the forearm's during the pivot. Finger 3 from face
  # 2 to face 5: with 0 the wrist passes its singularity (joints 4 and 6 need
  # a flip at ~50 deg of pivot); with -11.5 they swing 130 deg, continuously,
  # but joint 4 ends at -168.3 deg, 1.7 deg from its limit, and a bracket on
  # face 5 stalls there; with -25 it ends at -154.7 deg (sim seed 1).
  placement_yaw_deg: -25
  # The brackets beside a switch (switch-face's `bracket`, seed Figs. 6.16-6.17)
  # are refused if the contact comes this near the face's border.
  bracket_edge_clearance_in: 0.04

# The held cube's orientation for every plan of it (decision 63; on its faces
# only: on its edges the pads see an edge, not a face normal).
#   dead_reckoning: the rotations planned since the acquire, summed (seed 5.4);
#   touch: measured before each step, roll and face switch from the face
#     normals the pads feel under the fingers (haptics' contact fit, then the
#     rotation nearest them), dead reckoning where they cannot tell.
cube_orientation:
  source: touch
  max_face_angle_deg: 20   # a contact this far from every face's normal is not used (an edge)
  # Touch replaces dead reckoning only when they differ by this much: with
  # +-0.5 deg joint zero offsets the pads' measurement is itself up to 1.2 deg
  # off (the fingertips' orientations come from the joints), and taking it
  # for a cube nothing had turned made 2 of 10 plain face switches miss the
  # edge (sim seeds 2, 6). The last step's sizing uses the pads' own before
  # and after, where that error cancels.
  min_correction_deg: 1.5
