tactus_add_test(config_test SOURCES section_reader_test.cc data_path_test.cc unknown_keys_test.cc
                        hostile_yaml_test.cc
                DEPS tactus::config)

# libFuzzer on the YAML loaders users write for, the daemon config and scenarios, from the
# shipped files, for a bounded count of inputs each (label fuzz; docs/reliability.md).
set(TACTUS_CONFIG_FUZZ_RUNS 3000 CACHE STRING "How many inputs each config fuzz test runs")
set(config_fuzz_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/config_fuzzer.cc
    ${PROJECT_SOURCE_DIR}/src/app/daemon_config.cc ${PROJECT_SOURCE_DIR}/src/app/scenario_load.cc
    ${PROJECT_SOURCE_DIR}/src/config/yaml.cc ${PROJECT_SOURCE_DIR}/src/config/data_path.cc
    ${PROJECT_SOURCE_DIR}/src/config/section_reader.cc
    ${PROJECT_SOURCE_DIR}/src/control/command.cc
    ${PROJECT_SOURCE_DIR}/src/control/supervisor_state.cc
    ${PROJECT_SOURCE_DIR}/src/comms/udpm_receiver.cc)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/daemon_config_corpus
                    ${CMAKE_CURRENT_BINARY_DIR}/daemon_config_seed
                    ${CMAKE_CURRENT_BINARY_DIR}/scenario_corpus
                    ${CMAKE_CURRENT_BINARY_DIR}/scenario_seed)
file(COPY ${PROJECT_SOURCE_DIR}/config/tactusd.yaml
     DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/daemon_config_seed)
file(GLOB scenario_seeds ${PROJECT_SOURCE_DIR}/config/scenarios/*.yaml)
# Inputs that once broke a loader stay in the seeds, so every run replays them.
file(GLOB scenario_regressions ${CMAKE_CURRENT_SOURCE_DIR}/scenario_regressions/*)
file(COPY ${scenario_seeds} ${scenario_regressions} DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/scenario_seed)
foreach(kind daemon_config scenario)
  set(defines TACTUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(kind STREQUAL "scenario")
    list(APPEND defines TACTUS_FUZZ_SCENARIO)
  endif()
  tactus_add_fuzzer(${kind}_fuzzer TEST config.${kind}_fuzz RUNS ${TACTUS_CONFIG_FUZZ_RUNS}
    SOURCES ${config_fuzz_sources}
    DEFINES ${defines}
    INCLUDES ${PROJECT_BINARY_DIR}/generated /usr/include/eigen3
    DEPENDS tactus_lcm_types
    LIBS -lyaml-cpp
    ARGS -max_len=16384 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${kind}-
         ${CMAKE_CURRENT_BINARY_DIR}/${kind}_corpus ${CMAKE_CURRENT_BINARY_DIR}/${kind}_seed)
endforeach()
