# The control loop's pieces (docs/architecture.md): trajectories, the contour
# streamer, loop timing, the supervisor's kernel, its skills and monitors.
tactus_add_layer(control
  SOURCES trajectory.cc contour_streamer.cc timing.cc command.cc supervisor.cc supervisor_state.cc move_planner.cc
          async_board.cc skill.cc hand_motion.cc monitors.cc skills/move_skills.cc
          skills/rotate_skill.cc skills/object_skills.cc skills/face_switch_skill.cc
          skills/calibrate_skill.cc
  PUBLIC_DEPS tactus::core tactus::kinematics tactus::board tactus::fuzzy tactus::contact)
