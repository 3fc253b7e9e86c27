# Every published result of docs/results.md and the README comes from an entry
# here: a scenario file, its seeds (default: the file's own `seed`) and its sweep
# options. `make results [FAMILY=name]` runs what is stale into results/data/
# and regenerates the docs' tables; `guard` is the seed CI reruns and compares
# with the data (the test `results_guard`; docs/results-data.md).

# How far a guard rerun may stray from the recorded figure before CI fails.
# Lockstep runs are deterministic: on this machine a rerun is exact; the
# tolerances allow for another CPU's libm.
tolerances:
  rotation_deg: 0.05      # achieved rotation, its error, the off-axis part
  translation_in: 0.005   # any component of the object's translation
  sim_time_s: 0.5

# An entry's `patch` is merged into its scenario file (mappings key by key, lists
# such as `steps` replaced) to make a variant; top-level keys starting with x-
# may hold YAML anchors for such patches and are not read otherwise.

families:
  table6_1:
    title: "Seed Table 6.1: single fixed-point motions"
    entries:
      - scenarios: config/scenarios/table6_1
    guard:
      - {entry: trial3_rotate_z_pcwf}

  table6_4:
    title: "Seed Table 6.4: open loop, reconfiguring between steps"
    entries:
      - scenarios: config/scenarios/table6_4
    guard:
      - {entry: row2_z45_step15}

  table6_5:
    title: "Seed Table 6.5: closed loop"
    entries:
      - scenarios: config/scenarios/table6_5
    guard:
      - {entry: row2_111_step15}

  cube_table6_2:
    title: "Seed Table 6.2: the cube"
    entries:
      - scenarios: config/scenarios/cube/table6_2
    guard:
      - {entry: trial4_rotate_z_compliant}

  goal_runs:
    title: "The goal runs, without calibration error"
    entries:
      - {scenario: config/scenarios/rotate_ball_z_360.yaml}
      - {scenario: config/scenarios/rotate_ball_axis_180.yaml}
      - {scenario: config/scenarios/rotate_ball_z_90.yaml}
      - {scenario: config/scenarios/rotate_ball_z.yaml}
    guard:
      - {entry: rotate_ball_z_90}

  acquire:
    title: "Acquire the ball and lift it"
    entries:
      - {scenario: config/scenarios/acquire_ball.yaml}
      - {id: perturbed_seeds, scenario: config/scenarios/acquire_ball_perturbed.yaml, seeds: 1-6}
    guard:
      - {entry: acquire_ball}

  # 90 deg about z in 30-degree steps with regrasps (rotate_ball_z_90.yaml), the
  # ball's mass or stiffness changed in the simulator by a patch, the controller
  # told or not (decisions 57, 58).
  objects:
    title: "Heavier and softer balls: the weight and the compliance as inputs"
    entries:
      - {id: mass_0.3_bench, title: "0.3 kg (the bench's), told nothing", scenario: config/scenarios/rotate_ball_z_90.yaml, seeds: 1-5}
      - {id: mass_1_not_told, title: "1 kg, told nothing (the seed's controller)", scenario: config/scenarios/rotate_ball_z_90.yaml, seeds: 1-5,
         patch: {sim: {object_mass_kg: 1}}}
      - {id: mass_2_not_told, title: "2 kg, told nothing", scenario: config/scenarios/rotate_ball_z_90.yaml, seeds: 1-5,
         patch: {sim: {object_mass_kg: 2}}}
      - {id: mass_3_not_told, title: "3 kg, told nothing", scenario: config/scenarios/rotate_ball_z_90.yaml, seeds: 1-5,
         patch: {sim: {object_mass_kg: 3}}}
      - {id: heavy_ball_told_seeds, title: "3 kg, told the mass", scenario: config/scenarios/ci/rotate_heavy_ball_weight.yaml, seeds: 1-5}
      - {id: mass_4_told, title: "4 kg, told the mass", scenario: config/scenarios/ci/rotate_heavy_ball_weight.yaml, seeds: 1-5,
         patch: {sim: {object_mass_kg: 4}, steps: [enable, {set-parameter: {name: object_mass_kg, value: 4}},
           {acquire: {timeout_s: 30}}, {rotate: {axis: [0, 0, 1], angle_deg: 90, max_step_deg: 30, finger_model: CF, timeout_s: 400}},
           {wait: {duration_s: 0.5}}, {release: {timeout_s: 30}}, {wait: {duration_s: 0.5}}]}}
      - {id: mass_5_told, title: "5 kg, told the mass", scenario: config/scenarios/ci/rotate_heavy_ball_weight.yaml, seeds: 1-5,
         patch: {sim: {object_mass_kg: 5}, steps: [enable, {set-parameter: {name: object_mass_kg, value: 5}},
           {acquire: {timeout_s: 30}}, {rotate: {axis: [0, 0, 1], angle_deg: 90, max_step_deg: 30, finger_model: CF, timeout_s: 400}},
           {wait: {duration_s: 0.5}}, {release: {timeout_s: 30}}, {wait: {duration_s: 0.5}}]}}
      - {id: soft_5000_measured, title: "5000 N/m, compliance measured", scenario: config/scenarios/ci/rotate_soft_ball_compliance.yaml, seeds: 1-5,
         patch: {sim: {object_stiffness_n_m: 5000}}}
      - {id: soft_ball_measured_seeds, title: "2000 N/m, compliance measured", scenario: config/scenarios/ci/rotate_soft_ball_compliance.yaml, seeds: 1-5}
      - {id: soft_1000_measured, title: "1000 N/m, compliance measured", scenario: config/scenarios/ci/rotate_soft_ball_compliance.yaml, seeds: 1-5,
         patch: {sim: {object_stiffness_n_m: 1000}}}
      - {id: soft_500_measured, title: "500 N/m, compliance measured", scenario: config/scenarios/ci/rotate_soft_ball_compliance.yaml, seeds: 1-5,
         patch: {sim: {object_stiffness_n_m: 500}}}
      - {id: soft_5000_told, title: "5000 N/m, told 4 mm/V (the seed's controller)", scenario: config/scenarios/ci/rotate_soft_ball_compliance.yaml, seeds: 1-5,
         patch: {sim: {object_stiffness_n_m: 5000}, steps: &not_measured [enable, {set-parameter: {name: measure_compliance, value: 0}},
           {acquire: {timeout_s: 30}}, {rotate: {axis: [0, 0, 1], angle_deg: 90, max_step_deg: 30, finger_model: CF, timeout_s: 400}},
           {wait: {duration_s: 0.5}}, {release: {timeout_s: 30}}, {wait: {duration_s: 0.5}}]}}
      - {id: soft_2000_told, title: "2000 N/m, told 4 mm/V", scenario: config/scenarios/ci/rotate_soft_ball_compliance.yaml, seeds: 1-5,
         patch: {steps: *not_measured}}
      - {id: soft_1000_told, title: "1000 N/m, told 4 mm/V", scenario: config/scenarios/ci/rotate_soft_ball_compliance.yaml, seeds: 1-5,
         patch: {sim: {object_stiffness_n_m: 1000}, steps: *not_measured}}
      - {id: soft_2000_measured_offsets, title: "2000 N/m, measured, ±0.5° zero offsets (not calibrated), 2 mV pad noise",
         scenario: config/scenarios/ci/rotate_soft_ball_compliance.yaml, seeds: 1-10, options: {zero_offset_deg: 0.5, pad_noise_sigma_v: 0.002}}
    guard:
      - {entry: heavy_ball_told_seeds, seed: 1}

  calibration:
    title: "Zero-offset calibration by touch"
    entries:
      - {scenario: config/scenarios/ci/calibrate_ball.yaml}
    guard:
      - {entry: calibrate_ball}

  goal_calibrated:
    title: "The goal runs with calibration error, calibrated by touch first"
    entries:
      - {id: z360_calibrated_report, scenario: config/scenarios/goal/rotate_ball_z_360_calibrated.yaml, seeds: 1001-1100}
      - {id: axis180_calibrated_report, scenario: config/scenarios/goal/rotate_ball_axis_180_calibrated.yaml, seeds: 1001-1100}
      - {id: z360_calibrated_tuning, scenario: config/scenarios/goal/rotate_ball_z_360_calibrated.yaml, seeds: 1-20}
      - {id: axis180_calibrated_tuning, scenario: config/scenarios/goal/rotate_ball_axis_180_calibrated.yaml, seeds: 1-20}
      - {id: z30_calibrated_short, scenario: config/scenarios/ci/rotate_ball_z_30_calibrated.yaml}
    guard:
      - {entry: z30_calibrated_short}

  goal_uncalibrated:
    title: "The goal runs with calibration error, not calibrated"
    entries:
      - {id: z360_report, scenario: config/scenarios/goal/rotate_ball_z_360.yaml, seeds: 1001-1100}
      - {id: axis180_report, scenario: config/scenarios/goal/rotate_ball_axis_180.yaml, seeds: 1001-1100}
      - {id: z90_closed_tuning, scenario: config/scenarios/goal/compare_z90_closed.yaml, seeds: 1-20}
      - {id: z90_open_tuning, scenario: config/scenarios/goal/compare_z90_open.yaml, seeds: 1-20}
      - {id: z30_goal_tuning, scenario: config/scenarios/rotate_ball_z_goal.yaml, seeds: 1-20}
    guard:
      - {entry: z90_closed_tuning, seed: 1}

  rolling:
    title: "Rolling reconfiguration (the seed's method)"
    entries:
      - scenarios: config/scenarios/rolling
      - {scenario: config/scenarios/ci/rotate_ball_z_10_rolling.yaml}
      - {scenario: config/scenarios/ci/rotate_ball_z_10_rolling_pairs.yaml}
      - {scenario: config/scenarios/ci/rotate_ball_three_fingers_rolling.yaml}
      - {id: z45_rolling_seeds, scenario: config/scenarios/rolling/table6_4_row2_z45_step15.yaml, seeds: 1-10}
      - {id: z10_rolling_offsets_seeds, scenario: config/scenarios/ci/rotate_ball_z_10_rolling.yaml, seeds: 1-10,
         options: {zero_offset_deg: 0.5, pad_noise_sigma_v: 0.002}}
    guard:
      - {entry: rotate_ball_z_10_rolling_pairs}

  cube:
    title: "The cube past one step: faces, edges, face switches"
    entries:
      - {scenario: config/scenarios/ci/cube_faces_steps_without_regrasp.yaml}
      - {id: faces_60_offsets_seeds, scenario: config/scenarios/ci/cube_faces_steps_without_regrasp.yaml, seeds: 1-10,
         options: {zero_offset_deg: 0.5, pad_noise_sigma_v: 0.002}}
      - {scenario: config/scenarios/ci/cube_faces_past_reach.yaml}
      - {scenario: config/scenarios/ci/cube_rolling_faces.yaml}
      - {id: rolling_faces_offsets_seeds, scenario: config/scenarios/ci/cube_rolling_faces.yaml, seeds: 1-10,
         options: {zero_offset_deg: 0.5, pad_noise_sigma_v: 0.002}}
      - {scenario: config/scenarios/ci/cube_rolling_faces_three_fingers.yaml}
      - {id: edge_rolling_seeds, scenario: config/scenarios/ci/cube_edge_rolling.yaml, seeds: 1-10}
      - {id: edge_rolling_30_seeds, scenario: config/scenarios/ci/cube_edge_rolling_30.yaml, seeds: 1-10}
      - {scenario: config/scenarios/cube/face_switch_2_to_5.yaml}
      - {scenario: config/scenarios/cube/face_switch_brackets_2_to_5.yaml}
      - {id: face_switch_brackets_offsets_seeds, scenario: config/scenarios/cube/face_switch_brackets_2_to_5.yaml,
         seeds: 1-10, options: {zero_offset_deg: 0.5, pad_noise_sigma_v: 0.002}}
      - {scenario: config/scenarios/ci/cube_face_switch_2_to_5.yaml}
      - {scenario: config/scenarios/ci/cube_face_switch_short_approach.yaml}
      # Regrasping on the faces (decision 59): 60 deg about z in 30-degree steps.
      - {id: faces_60_5000, title: "faces, 60° in 30° steps, a 5000 N/m cube", scenario: config/scenarios/ci/cube_faces_steps_without_regrasp.yaml,
         patch: {sim: {object_stiffness_n_m: 5000}}}
      - {id: faces_60_1000, title: "faces, 60° in 30° steps, a 1000 N/m cube", scenario: config/scenarios/ci/cube_faces_steps_without_regrasp.yaml,
         patch: {sim: {object_stiffness_n_m: 1000}}}
      - {id: faces_60_rigid, title: "faces, 60° in 30° steps, rigid tips", scenario: config/scenarios/ci/cube_faces_steps_without_regrasp.yaml,
         patch: {sim: {finger_type: rigid}}}
      - {id: faces_90, title: "faces, 90° in 30° steps", scenario: config/scenarios/ci/cube_faces_steps_without_regrasp.yaml,
         patch: {limits: {max_time_s: 200}, steps: [enable, {acquire: {timeout_s: 30}},
           {rotate: {axis: [0, 0, 1], angle_deg: 90, max_step_deg: 30, finger_model: PCwF, timeout_s: 150}}, {wait: {duration_s: 1.0}}]}}
      # The orientation by touch against dead reckoning (decision 63).
      - {id: rolling_faces_dead_reckoning, title: "rolled on the faces, dead reckoning", scenario: config/scenarios/ci/cube_rolling_faces.yaml,
         patch: {cube_orientation: dead_reckoning}}
      - {id: rolling_faces_dead_reckoning_offsets_seeds, title: "rolled on the faces, dead reckoning, ±0.5° zero offsets, 2 mV",
         scenario: config/scenarios/ci/cube_rolling_faces.yaml, seeds: 1-10, patch: {cube_orientation: dead_reckoning},
         options: {zero_offset_deg: 0.5, pad_noise_sigma_v: 0.002}}
      # On the edges (decision 56): rolling each finger on its edge against regrasping.
      - {id: edge_10_rolling_seeds, title: "edges, 10° in 5° steps, rolling", scenario: config/scenarios/ci/cube_edge_rolling.yaml, seeds: 1-10,
         patch: {steps: [enable, {set-parameter: {name: reconfigure, value: rolling}}, {acquire: {timeout_s: 30}},
           {rotate: {axis: [0, 0, 1], angle_deg: 10, max_step_deg: 5, finger_model: PCwF, timeout_s: 800}}, {wait: {duration_s: 1.0}}]}}
      - {id: edge_10_regrasp_seeds, title: "edges, 10° in 5° steps, regrasping", scenario: config/scenarios/ci/cube_edge_rolling.yaml, seeds: 1-10,
         patch: {steps: [enable, {set-parameter: {name: reconfigure, value: regrasp}}, {acquire: {timeout_s: 30}},
           {rotate: {axis: [0, 0, 1], angle_deg: 10, max_step_deg: 5, finger_model: PCwF, timeout_s: 800}}, {wait: {duration_s: 1.0}}]}}
      - {id: edge_20_regrasp_seeds, title: "edges, 20° in 10° steps, regrasping", scenario: config/scenarios/ci/cube_edge_rolling.yaml, seeds: 1-10,
         patch: {steps: [enable, {set-parameter: {name: reconfigure, value: regrasp}}, {acquire: {timeout_s: 30}},
           {rotate: {axis: [0, 0, 1], angle_deg: 20, max_step_deg: 10, finger_model: PCwF, timeout_s: 800}}, {wait: {duration_s: 1.0}}]}}
      - {id: edge_40_rolling_seeds, title: "edges, 40° in 10° steps, rolling", scenario: config/scenarios/ci/cube_edge_rolling.yaml, seeds: 1-10,
         patch: {steps: [enable, {set-parameter: {name: reconfigure, value: rolling}}, {acquire: {timeout_s: 30}},
           {rotate: {axis: [0, 0, 1], angle_deg: 40, max_step_deg: 10, finger_model: PCwF, timeout_s: 800}}, {wait: {duration_s: 1.0}}]}}
      - {id: edge_45_rolling_seeds, title: "edges, 45° in 15° steps, rolling", scenario: config/scenarios/ci/cube_edge_rolling.yaml, seeds: 1-10,
         patch: {steps: [enable, {set-parameter: {name: reconfigure, value: rolling}}, {acquire: {timeout_s: 30}},
           {rotate: {axis: [0, 0, 1], angle_deg: 45, max_step_deg: 15, finger_model: PCwF, timeout_s: 800}}, {wait: {duration_s: 1.0}}]}}
      - {id: trial6_edges_rolling_seeds, title: "Table 6.2 trial 6 on the edges, 45° about x in 22.5° steps, rolling",
         scenario: config/scenarios/rolling/table6_2_trial6_rotate_x_edge.yaml, seeds: 1-10}
      - {id: trial6_edges_regrasp_seeds, title: "Table 6.2 trial 6 on the edges, regrasping",
         scenario: config/scenarios/cube/table6_2/trial6_rotate_x_compliant_edge.yaml, seeds: 1-10}
    guard:
      - {entry: edge_rolling_seeds, seed: 1}

  # Knob studies: the seed's choices against ours, one setting changed from the
  # shipped configuration (a scenario `patch`, or a `config_patch` merged into a
  # copy of config/). docs/results.md "Studies".
  studies:
    title: "Studies: one setting changed, the seed's choice against ours"
    entries:
      # The seed's fixed-point plan (manipulation.yaml sampling.fixed_point_no_rolling: false,
      # the least-norm orientation that rolls the object along; decision 40).
      - {id: t61_trial1_seed_plan, title: "Table 6.1 trial 1 (5 in along y), the seed's plan", scenario: config/scenarios/table6_1/trial1_translate_y.yaml,
         config_patch: &seed_plan {manipulation.yaml: {sampling: {fixed_point_no_rolling: false}}}}
      - {id: t61_trial2_seed_plan, title: "Table 6.1 trial 2 (6 in along (1, 0, 1)), the seed's plan", scenario: config/scenarios/table6_1/trial2_translate_xz.yaml, config_patch: *seed_plan}
      - {id: t61_trial3_seed_plan, title: "Table 6.1 trial 3 (45° about z, PCwF), the seed's plan", scenario: config/scenarios/table6_1/trial3_rotate_z_pcwf.yaml, config_patch: *seed_plan}
      - {id: t61_trial4_seed_plan, title: "Table 6.1 trial 4 (45° about x, SF), the seed's plan", scenario: config/scenarios/table6_1/trial4_rotate_x_sf.yaml, config_patch: *seed_plan}
      - {id: t61_trial5_seed_plan, title: "Table 6.1 trial 5 (45° about x, CF), the seed's plan", scenario: config/scenarios/table6_1/trial5_rotate_x_cf.yaml, config_patch: *seed_plan}
      - {id: t61_trial6_seed_plan, title: "Table 6.1 trial 6 (45° about (1, 1, 1), PCwF), the seed's plan", scenario: config/scenarios/table6_1/trial6_rotate_111_pcwf.yaml, config_patch: *seed_plan}
      - {id: t62_trial2_seed_plan, title: "Table 6.2 trial 2 (the cube, 45° about z, rigid tips), the seed's plan", scenario: config/scenarios/cube/table6_2/trial2_rotate_z_rigid.yaml, config_patch: *seed_plan}
      - {id: t62_trial4_seed_plan, title: "Table 6.2 trial 4 (the cube, 45° about z, compliant tips), the seed's plan", scenario: config/scenarios/cube/table6_2/trial4_rotate_z_compliant.yaml, config_patch: *seed_plan}
      # How good must a calibration be: the controller told a fraction of the true zero
      # offsets (sim.oracle_zero_offset_fraction, a test-only knob), 360 deg about z, seeds 1-2.
      - {id: oracle_0, title: "none of the offsets known (not calibrated)", scenario: config/scenarios/goal/rotate_ball_z_360.yaml, seeds: 1-2}
      - {id: oracle_0.5, title: "half of the offsets known", scenario: config/scenarios/goal/rotate_ball_z_360.yaml, seeds: 1-2,
         patch: {sim: {oracle_zero_offset_fraction: 0.5}}}
      - {id: oracle_0.75, title: "three quarters known", scenario: config/scenarios/goal/rotate_ball_z_360.yaml, seeds: 1-2,
         patch: {sim: {oracle_zero_offset_fraction: 0.75}}}
      - {id: oracle_1, title: "all known", scenario: config/scenarios/goal/rotate_ball_z_360.yaml, seeds: 1-2,
         patch: {sim: {oracle_zero_offset_fraction: 1}}}
      - {id: oracle_calibrate, title: "calibrated by touch", scenario: config/scenarios/goal/rotate_ball_z_360_calibrated.yaml, seeds: 1-2}
      # The slip controller's depth input on the ball (fuzzy/slip_ball_depth.yaml, decision 52)
      # against the shipped station-x input (fuzzy/slip_ball_object.yaml).
      - {id: translate_rotate_station, title: "1 in along x, then 30° about z: station x (shipped)", scenario: config/scenarios/ci/translate_then_rotate_ball.yaml}
      - {id: translate_rotate_depth, title: "the same: depth", scenario: config/scenarios/ci/translate_then_rotate_ball.yaml,
         config_patch: &depth {tactusd.yaml: {acquire: {controller: fuzzy/slip_ball_depth.yaml}}}}
      - {id: z360_slip_check_station, title: "360° calibrated, the seed's slip check after every step: station x", scenario: config/scenarios/goal/rotate_ball_z_360_calibrated.yaml,
         seeds: 1-10, config_patch: {tactusd.yaml: {manipulate: {slip_check_after_step: true}}}}
      - {id: z360_slip_check_depth, title: "the same: depth", scenario: config/scenarios/goal/rotate_ball_z_360_calibrated.yaml,
         seeds: 1-10, config_patch: {tactusd.yaml: {acquire: {controller: fuzzy/slip_ball_depth.yaml}, manipulate: {slip_check_after_step: true}}}}
      - {id: z360_calibrated_depth, title: "360° calibrated, defaults: depth", scenario: config/scenarios/goal/rotate_ball_z_360_calibrated.yaml, seeds: 1-7, config_patch: *depth}
      - {id: axis180_calibrated_depth, title: "180° about (−1, 1, 1) calibrated, defaults: depth", scenario: config/scenarios/goal/rotate_ball_axis_180_calibrated.yaml, seeds: 1-10, config_patch: *depth}
      # The cube rolled home on its faces (ci/cube_rolling_faces.yaml, decision 54), one thing changed.
      - {id: rolling_faces_finger_return_0, title: "the finger's own coordinates left where a straight roll puts them (finger_return: 0)", scenario: config/scenarios/ci/cube_rolling_faces.yaml,
         config_patch: {manipulation.yaml: {reconfiguration: {finger_return: 0}}}}
      - {id: rolling_faces_rigid, title: "rigid tips", scenario: config/scenarios/ci/cube_rolling_faces.yaml, patch: {sim: {finger_type: rigid}}}
      - {id: rolling_faces_exact_stepper, title: "ODE's exact stepper", scenario: config/scenarios/ci/cube_rolling_faces.yaml, patch: {sim: {ode_stepper: exact}}}
      - {id: rolling_faces_exact_dead_reckoning, title: "ODE's exact stepper, dead reckoning", scenario: config/scenarios/ci/cube_rolling_faces.yaml,
         patch: {sim: {ode_stepper: exact}, cube_orientation: dead_reckoning}}
      - {id: rolling_faces_opposite_pair, title: "the opposite pair rolled together", scenario: config/scenarios/ci/cube_rolling_faces.yaml,
         patch: {steps: [enable, {set-parameter: {name: reconfigure, value: rolling}}, {set-parameter: {name: roll_together, value: opposite_pair}},
           {acquire: {timeout_s: 30}}, {rotate: {axis: [0, 0, 1], angle_deg: 10, max_step_deg: 5, finger_model: PCwF, timeout_s: 1400}}, {wait: {duration_s: 1.0}}]}}
      - {id: rolling_faces_20_step10, title: "20° in 10° steps", scenario: config/scenarios/ci/cube_rolling_faces.yaml,
         patch: {steps: [enable, {set-parameter: {name: reconfigure, value: rolling}}, {acquire: {timeout_s: 30}},
           {rotate: {axis: [0, 0, 1], angle_deg: 20, max_step_deg: 10, finger_model: PCwF, timeout_s: 1400}}, {wait: {duration_s: 1.0}}]}}
      # Face switches (decision 64): the plain switch over seeds with calibration error,
      # the 0.1 in brackets of CI, and the brackets under the bench's default QuickStep.
      - {id: face_switch_offsets_seeds, title: "the plain switch, ±0.5° zero offsets, 2 mV", scenario: config/scenarios/cube/face_switch_2_to_5.yaml,
         seeds: 1-10, options: {zero_offset_deg: 0.5, pad_noise_sigma_v: 0.002}}
      - {id: face_switch_offsets_every_measurement, title: "the same, every touch measurement taken (min_correction_deg: 0)", scenario: config/scenarios/cube/face_switch_2_to_5.yaml,
         seeds: 1-10, options: {zero_offset_deg: 0.5, pad_noise_sigma_v: 0.002}, config_patch: {manipulation.yaml: {cube_orientation: {min_correction_deg: 0}}}}
      - {id: face_switch_offsets_dead_reckoning, title: "the same, dead reckoning", scenario: config/scenarios/cube/face_switch_2_to_5.yaml,
         seeds: 1-10, options: {zero_offset_deg: 0.5, pad_noise_sigma_v: 0.002}, patch: {cube_orientation: dead_reckoning}}
      - {scenario: config/scenarios/ci/cube_face_switch_brackets.yaml}
      - {id: face_switch_brackets_quickstep, title: "0.25 in brackets under QuickStep (the bench's default stepper)", scenario: config/scenarios/cube/face_switch_brackets_2_to_5.yaml,
         patch: {sim: {ode_stepper: quick}}}
      # Rolling on the edges without the slip controller's closing after each roll (decision 56).
      - {id: edge_30_open_loop_seeds, title: "edges, 30° in 10° steps, rolls not closed under the slip controller", scenario: config/scenarios/ci/cube_edge_rolling_30.yaml,
         seeds: 1-10, patch: {steps: [enable, {set-parameter: {name: reconfigure, value: rolling}}, {acquire: {timeout_s: 30}},
           {rotate: {axis: [0, 0, 1], angle_deg: 30, max_step_deg: 10, finger_model: PCwF, closed_loop: false, timeout_s: 800}}, {wait: {duration_s: 1.0}}]}}
      # Regrasp settings tuned on seeds 1-20 (the goal's 360 deg about z, not calibrated).
      - {id: z360_tuning_shipped, title: "360°, not calibrated, shipped settings", scenario: config/scenarios/goal/rotate_ball_z_360.yaml, seeds: 1-20}
      - {id: z360_tuning_no_squeeze, title: "the same, no extra squeeze of the perpendicular pair (regrasp_squeeze_in: 0)", scenario: config/scenarios/goal/rotate_ball_z_360.yaml,
         seeds: 1-20, config_patch: {tactusd.yaml: {manipulate: {regrasp_squeeze_in: 0}}}}
      - {id: z360_tuning_squeeze_1.5mm, title: "the same, 1.5 mm of extra squeeze", scenario: config/scenarios/goal/rotate_ball_z_360.yaml,
         seeds: 1-20, config_patch: {tactusd.yaml: {manipulate: {regrasp_squeeze_in: 0.06}}}}
      - {id: z360_tuning_slip_check, title: "the same, the seed's slip check after every step", scenario: config/scenarios/goal/rotate_ball_z_360.yaml,
         seeds: 1-20, config_patch: {tactusd.yaml: {manipulate: {slip_check_after_step: true}}}}
      # Rolling on the edges by SUPCI instead of the straight roll (decision 56).
      - {id: edge_20_supci, title: "edges, 20° in 10° steps, rolled by SUPCI", scenario: config/scenarios/ci/cube_edge_rolling.yaml,
         config_patch: {manipulation.yaml: {reconfiguration: {edge_planner: supci}}}}
    guard:
      - {entry: t61_trial3_seed_plan}

# The README's table of results: one row per entry, its figure rendered from the data.
readme:
  - {capability: "Acquire the ball and lift it (seed C.8)", entry: acquire/acquire_ball, show: lift, anchor: "#the-seeds-tables"}
  - {capability: "One fixed-point rotation, seed Table 6.1", entry: table6_1/trial3_rotate_z_pcwf, show: seed_rotation, anchor: "#table-61"}
  - {capability: "Open loop, seed Table 6.4", entry: table6_4/row1_z60_step10, show: seed_rotation, anchor: "#table-64"}
  - {capability: "Closed loop, seed Table 6.5", entry: table6_5/row1_z_step10, show: seed_rotation, anchor: "#table-65"}
  - {capability: "The cube, seed Table 6.2", entry: cube_table6_2/trial4_rotate_z_compliant, show: seed_rotation, anchor: "#table-62-the-cube"}
  - {capability: "A full turn of the ball, then released", entry: goal_runs/rotate_ball_z_360, show: rotation, anchor: "#the-goal-runs"}
  - {capability: "Half a turn about (−1, 1, 1)", entry: goal_runs/rotate_ball_axis_180, show: rotation, anchor: "#the-goal-runs"}
  - {capability: "360° about z with ±0.5° zero offsets and pad noise, calibrated by touch first, report seeds", entry: goal_calibrated/z360_calibrated_report, show: sweep, anchor: "#calibrated-by-touch-first"}
  - {capability: "180° about (−1, 1, 1), the same", entry: goal_calibrated/axis180_calibrated_report, show: sweep, anchor: "#calibrated-by-touch-first"}
  - {capability: "Zero-offset calibration by touch", entry: calibration/calibrate_ball, show: calibration, anchor: "#calibrated-by-touch-first"}
  - {capability: "Fingers rolled home by Lie brackets (the seed's method), seeds 1–10", entry: rolling/z45_rolling_seeds, show: sweep, anchor: "#rolling-reconfiguration"}
  - {capability: "The cube on its faces past one step, seeds 1–10 with zero offsets", entry: cube/faces_60_offsets_seeds, show: sweep, anchor: "#the-cube-past-one-step"}
  - {capability: "The cube on its edges, fingers rolled on the edges, seeds 1–10", entry: cube/edge_rolling_seeds, show: sweep, anchor: "#the-cube-past-one-step"}
  - {capability: "The cube's orientation by touch, fingers rolled on the faces", entry: cube/cube_rolling_faces, show: rotation, anchor: "#the-cube-past-one-step"}
  - {capability: "A finger over an edge onto the next face (seed 6.3.2)", entry: cube/face_switch_2_to_5, show: outcome, anchor: "#the-cube-past-one-step"}
  - {capability: "The same between Lie brackets (seed Figs. 6.16–6.17)", entry: cube/face_switch_brackets_2_to_5, show: outcome, anchor: "#the-cube-past-one-step"}
  - {capability: "A 3 kg ball, its weight an input of the slip controller (seed 6.4.2), seeds 1–5", entry: objects/heavy_ball_told_seeds, show: sweep, anchor: "#heavier-and-softer-balls"}
  - {capability: "A soft ball (2000 N/m), its compliance measured (seed 6.4.2), seeds 1–5", entry: objects/soft_ball_measured_seeds, show: sweep, anchor: "#heavier-and-softer-balls"}
