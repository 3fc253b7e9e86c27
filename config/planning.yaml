# SUPCI steering (seed 3.3, 4.1, 4.2, 5.8): system parameters and planner
# defaults. SI unless a key says otherwise (x_m / x_in for lengths).

systems:
  car:
    # Seed 4.1 never prints the wheelbase. 0.594 m reproduces its one-pass end
    # state (1.85, 0.84, 0, 0) for (0,0,0,0) -> (1,1,0,0); see docs/planning.md.
    wheelbase_m: 0.594
  sphere-plane:
    finger_radius_m: 1.0      # seed 4.2 uses the unit sphere
  sphere-sphere:
    object_radius_in: 4.25    # seed C.1: the ball
    finger_radius_in: 1.1     # seed 5.1: the ~2.2 in fingertip ball
  cube:
    half_width_in: 2.875      # seed C.1: the cube, 2.875 in from centre to face
    finger_radius_in: 1.375   # seed 5.1: the 2.75 in compliant tips (decision 9)
  sphere-edge:                # a fingertip on the cube's edge, rounded (decision 56)
    edge_radius_in: 0.02      # [choice] as manipulation.yaml reconfiguration.edge_radius_in
    finger_radius_in: 1.375   # seed 5.1: the compliant tips

steering:
  max_length: 0               # longest bracket; 0 = shortest reaching full rank
  rank_tolerance: 1.0e-9      # singular values below tol * max(1, s_max) count as 0
  nominal: at_start           # at_start (seed 4.1.6) | along_trajectory
  eliminated: fold            # execute | fold | ignore (coordinates of eliminated brackets)
  h_integration: exact        # exact (constant v: coordinates of exp(sum v_i B_i)) | rk4
  mirror_brackets: false      # realise bracket flows by their mirror sequences
  h_steps: 200                # RK4 steps for dh/dt = Q(h) v on [0, 1] (rk4, or v along the line)
  flow_step_s: 1.0e-3         # RK4 step bound when executing segments

iterative:
  tolerance: 0.01             # seed 4.1.7 "configuration error ceiling"
  # critical_distance: 0.707  # absent = no limit (seed Fig. 4.5)
  max_iterations: 20
  norm_weights: []            # empty = all 1 (the seed mixes metres and radians)

cube:                         # face switching on the cube (seed 5.9, 6.3.2; docs/planning.md)
  pivot_rate_rad_per_s: 1.0   # the finger turns pi/2 about an edge at this rate
  max_switches: 16            # face switches allowed in one executed pass
