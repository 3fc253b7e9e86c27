# tactusd's wiring: config, threads, LCM, systemd notify, scenarios (docs/architecture.md §4).
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
tactus_add_layer(app
  SOURCES daemon_config.cc daemon.cc notify.cc perturb.cc scenario_load.cc scenario.cc
          scenario_csv.cc scenario_driver.cc scenario_probes.cc scenario_setup.cc
          scenario_summary.cc sha256.cc sweep.cc board_backend.cc calibration_estimator.cc
          cube_planner.cc daemon_build.cc held_object.cc object_planner.cc planner_service.cc
          status_channels.cc
  PUBLIC_DEPS tactus::comms tactus::control tactus::kinematics tactus::board tactus::sim tactus::haptics tactus::fuzzy tactus::planning
  PRIVATE_DEPS tactus::config PkgConfig::SYSTEMD nlohmann_json::nlohmann_json)

# The version and git revision for scenario provenance, refreshed on every build.
set(build_info_header ${CMAKE_CURRENT_BINARY_DIR}/generated/tactus/build_info.h)
add_custom_target(tactus_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${build_info_header}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/BuildInfo.cmake
  BYPRODUCTS ${build_info_header}
  COMMENT "git revision for provenance" VERBATIM)
add_dependencies(tactus_app tactus_build_info)
target_include_directories(tactus_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
