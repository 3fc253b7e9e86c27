# tactusd: the daemon's configuration. Validated once at start
# (`tactusd --check-config`); every error names this file, the field and the value.

backend: sim              # sim (the ODE test bed behind three SimBoards) | fake (ideal in-process boards) | galil
seed: 1                   # the simulation's seed: a lockstep run is reproducible from it
mode: realtime            # realtime (wall clock, for clients) | lockstep (virtual time, scenarios and tests)
galil:                    # backend galil: the three boards (or tactus-galil-sim --port 5023)
  boards: ["127.0.0.1:5023", "127.0.0.1:5024", "127.0.0.1:5025"]
  reply_timeout_s: 0.2
bench: testbed.yaml       # kinematics of the bench, relative to this file
boards: boards.yaml       # wiring of the three boards, relative to this file
haptics: haptics.yaml     # fingertip pads: ADC, calibration, thresholds
manipulation: manipulation.yaml  # fixed-point plans of the held object (rotate, translate)

control:
  rate_hz: 1000           # control tick; the Galil servo sample is TM 1000 us
  overrun_hold_after: 50  # deadlines missed in a row (a tick k periods late missed k+1) before the supervisor holds

realtime:
  enable: true            # try SCHED_FIFO, mlockall, CPU pinning, 1 ns timer slack
  priority: 80
  cpu: 1                  # pin the control thread here (-1: no pinning)
  lock_memory: true

streamer:
  dt: 3                   # DT n: 2^n samples per segment (the seed used 8 = 256 ms; 6.4.3)
  buffer_low_segments: 3
  buffer_target_segments: 6
  stop_time_s: 0.25       # e-stop and hold decelerate to rest within this (plus the buffer)
  # Motor limits per joint (counts/s, counts/s^2): about 1 rad/s and 4 rad/s^2
  # at each joint through the configured encoders (config/testbed.yaml).
  max_velocity_counts_s: [10000, 17000, 8500, 12000, 11000, 12000]
  max_accel_counts_s2: [40000, 68000, 34000, 48000, 44000, 48000]

planner:
  speed_fraction: 0.5     # plan simple moves at this fraction of the limits
  min_duration_s: 0.2

supervisor:
  lease_timeout_s: 0.25   # stop and hold when the motion's client stops heart-beating
  holding_lease_s: 10     # then only that client may resume for 10 s after its last command; after that, any client
  max_position_error_counts: 2000
  home_deg: [0, 0, 0, 0, 0, 0]     # joint angles of "home" (the zero offsets, seed 3.7)
  acquire_object: ball              # the object (testbed.yaml sim.objects)
  acquire_grasp: ""                 # approach pose from testbed.yaml `acquisition`; "" the object's own (e.g. cube_edge)
  max_fingertip_force_n: 40         # any pad force above this halts every axis and latches a fault
  plan_timeout_s: 5                 # a motion whose plan has not come after this gives up (plans take milliseconds)
  # The pads' own health (docs/reliability.md, "Pads"): a reading that is not a force
  # (haptics.yaml fault_below_v, the converter's rail) for this long latches a pad fault,
  pad_fault_confirm_s: 0.01
  # and so does a loaded pad frozen to the count for this long while its finger moved by
  # at least this much at some joint (0: not checked).
  pad_stuck_after_s: 1.0
  pad_stuck_motion_deg: 1.0

acquire:                  # after the approach: close under the slip controller, then lift (seed C.8, 5.3)
  close: true             # false: acquire is the approach only
  controller: fuzzy/slip_ball_object.yaml  # relative to this file; the seed's slip_ball.yaml with the object's weight and compliance as inputs (the seed's exactly for <= 0.5 kg, <= 8 mm/V)
  object_controllers:     # per grasp or object (testbed.yaml acquisition names; a scenario's object/grasp), instead of controller
    cube: fuzzy/slip_cube.yaml
    cube_edge: fuzzy/slip_cube_depth.yaml   # on the edges: the depth input (seed 6.4.2), one controller for faces and edges
  object_mass_kg: 0.3     # what a controller with a 'weight' input is told (set-parameter object_mass_kg); the ball, testbed.yaml
  object_compliance_mm_per_v: 4    # what a 'compliance' input is told until measured (set-parameter object_compliance_mm_per_v); the bench's ball
  measure_compliance: true         # the acquire measures it from the finger pairs' widths against their pad volts (decision 58)
  tolerance_in: 0.05      # stop closing when every |delta| is below this (seed 5.3)
  gain: 0.3               # fraction of delta applied per step; the seed's 1.0 limit-cycles on a stiff ball
  object_gains:           # per grasp or object, instead of gain
    cube_edge: 0.15       # an edge loads the pads more steeply than a face: 0.3 limit-cycles there (0 <-> 6 V)
  max_iterations: 25
  travel_limit_in: 2      # past the approach with no pad loaded: fault, nothing is there
  lift_in: 5              # seed C.8

manipulate:               # rotations beyond one step, and release (seed 5.13, Figs. 5.27-5.29; docs/manipulation.md)
  reconfigure: regrasp    # between steps: regrasp (one finger at a time backs off, returns home, closes) | rolling (rolls home by Lie brackets, decision 49) | none
  roll_together: one      # rolling: one finger at a time (the seed) | opposite_pair (a finger and its opposite, the other two holding) | hand (all at once)
  max_step_deg: 30        # fixed-point step when a rotate command gives none (seed: 10-15; our limits: docs/manipulation.md)
  retract_in: 1           # regrasp: back off along the fingertip's -x
  release_open_in: 2      # release: after lowering by the lift, open along -x
  regrasp_squeeze_in: 0.1   # the regrasping finger's perpendicular pair presses this much further in meanwhile (2.5 mm)
  regrasp_relieve_in: 0     # ... and its opposite backs off this much meanwhile
  slip_check_after_step: false  # seed 5.13's slip check of every finger after a step; lighter grips and more drops here
  edge_confirm_s: 0.02      # switch-face: the pads must read "edge" this long (after "face") before the approach stops
  edge_approach_retries: 1  # switch-face: an approach ending on the face with no edge felt goes on, one overshoot further, this often

calibration:              # joint zero offsets by touch (`calibrate`, docs/calibration.md; seed 3.7)
  load: ""                # offsets to apply at start (a file `calibrate` saved, relative to this file); "" none
  save: ""                # `calibrate` writes its offsets here (relative to this file); "" nowhere
  ball_centre_in: [47, 47, 8.5]  # nominal centre of the ball on its stand, palm frame (the bench's layout, seed 5.1/C.8)
  standoff_in: 0.5        # a probe starts this far off the nominal sphere ...
  transit_in: 1.0         # ... and moves between touches this far off it;
  return_in: 3.0          # after the last, back in front of the ball this far off it (clear of it on the way)
  coarse_step_in: 0.06    # 1.5 mm steps along the fingertip x axis until the pads feel the ball,
  fine_step_in: 0.008     # then one coarse step back and 0.2 mm steps
  max_travel_in: 1.0      # past the start with nothing felt: the touch is skipped
  threshold_v: 0.1        # felt: the finger's largest pad voltage at or above this (0.07 N)
  settle_s: 0.05          # after each step, before the pads are read
  offset_sigma_deg: 0.5   # prior per joint (the homing error's bound); holds what touches cannot see (joint 6)
  centre_sigma_in: 0.2    # prior on the ball centre (5 mm)
  distance_sigma_in: 0.1  # prior on the centre distance at first feel, r_o + r_f less a squeeze
  touch_sigma_in: 0.004   # one touch's distance error (0.1 mm: the fine step's quantisation, the pad noise)
  max_rms_residual_in: 0.02   # touches fitting worse (0.5 mm) are refused, not applied
  max_iterations: 20
  # Touches, the same for every arm in its station frame: [azimuth, elevation,
  # roll] in degrees -- where on the ball (azimuth about the station z from its
  # x axis, elevation above the horizontal through the centre), the fingertip
  # aimed at the centre, rolled about its own x axis. Spread over the ball and
  # the wrist so that every joint but the roll (joint 6, on the finger's axis)
  # moves the fingertip; by the bench's symmetry the four fingers' pushes
  # cancel sideways. Ordered so that consecutive touches are near each other.
  touches_deg:
    - [0, 0, 0]
    - [0, 30, 0]
    - [-30, 25, 30]
    - [-35, 0, 0]
    - [-30, -10, -30]
    - [0, -15, 0]
    - [30, -10, 30]
    - [35, 0, 0]
    - [30, 25, -30]

lcm:
  url: "udpm://239.255.76.67:7667?ttl=0"  # ttl=0: never leaves this host (LCM has no authentication)
  channel_prefix: ""
  status_rate_hz: 100      # TACTUS_STATUS on a fixed schedule (0.1-1000 Hz; docs/interfaces.md)
  publish_trajectories: true  # each released plan on TACTUS_TRAJECTORY, in chunks of at most 60 KiB (docs/interfaces.md)

commands:
  max_translation_m: 0.2    # 7.9 in: the seed commanded 6 in (Table 6.1)
  max_rotation_deg: 720
  max_step_deg: 60
  max_bracket_iterations: 100
  forget_client_after_s: 30 # a client silent this long (and holding no lease) is forgotten; the 32-id table never locks one out (docs/interfaces.md "Clients")

systemd:
  watchdog: true          # WATCHDOG=1 pings while the control loop is alive
