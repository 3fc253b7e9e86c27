# End-to-end tests of the command-line tools: run the real binaries.
tactus_add_test(cli_test SOURCES cli_test.cc DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE TACTUS_CLI="$<TARGET_FILE:tactus_cli>")
add_dependencies(cli_test tactus_cli)

tactus_add_test(cli_fuzzy_test SOURCES cli_fuzzy_test.cc DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_fuzzy_test PRIVATE TACTUS_CLI="$<TARGET_FILE:tactus_cli>")
add_dependencies(cli_fuzzy_test tactus_cli)

# tactusd and the CLI as separate processes over UDP multicast, in a network
# namespace the test creates (skipped where namespaces cannot be made).
add_test(NAME DaemonUdpmEndToEnd
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/daemon_udpm_test.sh $<TARGET_FILE:tactusd> $<TARGET_FILE:tactus_cli>
          ${PROJECT_BINARY_DIR}/generated/python)
set_tests_properties(DaemonUdpmEndToEnd PROPERTIES LABELS "e2e" SKIP_RETURN_CODE 77 TIMEOUT 120 RUN_SERIAL TRUE)
add_test(NAME DaemonLcmFloodKeepsMemoryBounded
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/daemon_lcm_flood_test.sh $<TARGET_FILE:tactusd> $<TARGET_FILE:tactus_cli>
          $<TARGET_FILE:comms_test>)
set_tests_properties(DaemonLcmFloodKeepsMemoryBounded PROPERTIES LABELS "e2e" SKIP_RETURN_CODE 77 TIMEOUT 120 RUN_SERIAL TRUE)
add_test(NAME DaemonGalilLinkEndToEnd
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/daemon_galil_test.sh $<TARGET_FILE:tactusd> $<TARGET_FILE:tactus_cli>
          $<TARGET_FILE:tactus_galil_sim> ${PROJECT_SOURCE_DIR}/config)
set_tests_properties(DaemonGalilLinkEndToEnd PROPERTIES LABELS "e2e" SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE)
add_test(NAME DaemonProcessFaults
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/daemon_process_test.sh $<TARGET_FILE:tactusd> $<TARGET_FILE:tactus_cli>
          ${PROJECT_SOURCE_DIR}/config)
set_tests_properties(DaemonProcessFaults PROPERTIES LABELS "e2e" SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE)
# The Python package (python/, in .venv) drives tactusd over UDP multicast: a session with
# the lease kept, a refusal, e-stop, a client closed mid-motion, the lcm-logger log read back.
add_test(NAME PythonClientEndToEnd
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python_client_test.sh $<TARGET_FILE:tactusd> $<TARGET_FILE:tactus_cli>
          ${TACTUS_PYTHON})
set_tests_properties(PythonClientEndToEnd PROPERTIES LABELS "e2e;python" SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE)
# `pip install ./python` into a fresh venv, without the build folder.
add_test(NAME PythonPackageInstalls COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python_install_test.sh)
set_tests_properties(PythonPackageInstalls PROPERTIES LABELS "python" TIMEOUT 300)
# `tactus scenario --lcmlog`: a lockstep run as an LCM log, read back with tactus.log.
add_test(NAME ScenarioLcmlogReadsBack
  COMMAND ${TACTUS_PYTHON} ${PROJECT_SOURCE_DIR}/tests/python/scenario_lcmlog_test.py
          $<TARGET_FILE:tactus_cli> ${PROJECT_SOURCE_DIR}/config/scenarios/acquire_ball.yaml)
set_tests_properties(ScenarioLcmlogReadsBack PROPERTIES LABELS "python" TIMEOUT 120)
# tactus-view in headless Chromium against a scenario run live: the bench drawn, the hand
# moving (the screenshots stay in build/view). Not serial: its own namespace and port, and it
# takes screenshots until the hand has moved, however loaded the machine.
add_test(NAME ViewInTheBrowser
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_test.sh $<TARGET_FILE:tactus_cli> ${TACTUS_PYTHON}
          ${PROJECT_BINARY_DIR}/view)
set_tests_properties(ViewInTheBrowser PROPERTIES LABELS "e2e;python" SKIP_RETURN_CODE 77 TIMEOUT 300)
# tactus-view's log source (--log): seeking a lockstep run's log, the pads' geometry.
add_test(NAME ViewReplaysALog
  COMMAND ${TACTUS_PYTHON} ${PROJECT_SOURCE_DIR}/tests/python/view_log_test.py
          $<TARGET_FILE:tactus_cli> ${PROJECT_SOURCE_DIR}/config/scenarios/acquire_ball.yaml
          ${PROJECT_SOURCE_DIR})
set_tests_properties(ViewReplaysALog PROPERTIES LABELS "python" TIMEOUT 120)
# `tactus scenario --mcap`: the run as MCAP with Foxglove schemas, read back.
add_test(NAME ScenarioMcapReadsBack
  COMMAND ${TACTUS_PYTHON} ${PROJECT_SOURCE_DIR}/tests/python/mcap_test.py
          $<TARGET_FILE:tactus_cli> ${PROJECT_SOURCE_DIR}/config/scenarios/acquire_ball.yaml)
set_tests_properties(ScenarioMcapReadsBack PROPERTIES LABELS "python" TIMEOUT 180)
# The report a person reads (docs/scenarios.md, "Reports"): a short rotation with regrasps.
add_test(NAME ScenarioReportReadsAtAGlance
  COMMAND ${TACTUS_PYTHON} ${PROJECT_SOURCE_DIR}/tests/python/report_test.py
          $<TARGET_FILE:tactus_cli>
          ${PROJECT_SOURCE_DIR}/config/scenarios/ci/rotate_ball_z_30_open_loop.yaml
          ${PROJECT_SOURCE_DIR}/config/scenarios/acquire_ball.yaml)
set_tests_properties(ScenarioReportReadsAtAGlance PROPERTIES LABELS "python" TIMEOUT 300)
# The Java types of lcm-spy match: only where they are built (a JDK and liblcm-java).
get_property(TACTUS_LCM_TYPES_JAR GLOBAL PROPERTY TACTUS_LCM_TYPES_JAR)
if(TACTUS_LCM_TYPES_JAR)
  add_test(NAME JavaTypesMatch
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/java_types_test.sh ${TACTUS_LCM_TYPES_JAR} ${TACTUS_PYTHON})
  set_tests_properties(JavaTypesMatch PROPERTIES LABELS "java" TIMEOUT 120)
endif()
# The in-process bindings (apps/python): where they are built.
get_property(TACTUS_NATIVE_DIR GLOBAL PROPERTY TACTUS_NATIVE_DIR)
if(TACTUS_NATIVE_DIR)
  add_test(NAME PythonNativeBindings
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${TACTUS_NATIVE_DIR}
            ${TACTUS_PYTHON} ${PROJECT_SOURCE_DIR}/tests/python/native_test.py
            $<TARGET_FILE:tactus_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(PythonNativeBindings PROPERTIES LABELS "python" TIMEOUT 120)
endif()
# The soak, short (scripts/soak.sh runs the hour): labelled slow and soak, outside the default run.
add_test(NAME DaemonSoakShort
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/soak.sh --duration-s 120 --build ${PROJECT_BINARY_DIR}
          --out ${CMAKE_CURRENT_BINARY_DIR}/soak)
set_tests_properties(DaemonSoakShort PROPERTIES LABELS "slow;soak" SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
add_test(NAME SystemdUnitIsSandboxed
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/systemd_unit_test.sh ${PROJECT_SOURCE_DIR}/config/systemd/tactusd.service 3.0)
set_tests_properties(SystemdUnitIsSandboxed PROPERTIES LABELS "unit" SKIP_RETURN_CODE 77 TIMEOUT 60)

tactus_add_test(cli_render_test SOURCES cli_render_test.cc DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_render_test PRIVATE TACTUS_CLI="$<TARGET_FILE:tactus_cli>")
add_dependencies(cli_render_test tactus_cli)

tactus_add_test(cli_report_test SOURCES cli_report_test.cc DEPS)
target_compile_definitions(cli_report_test PRIVATE TACTUS_CLI="$<TARGET_FILE:tactus_cli>")
add_dependencies(cli_report_test tactus_cli)

# tactusd's three threads under ThreadSanitizer, over UDP multicast in a network
# namespace: only in a build configured with -DTACTUS_TSAN=ON (label tsan). CI
# runs the script through `make tsan`, which builds tactusd alone with TSan
# and drives it with the normal build's CLI (docs/architecture.md, section 4).
if(TACTUS_TSAN)
  add_test(NAME DaemonRealtimeUnderTsan
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/daemon_tsan_test.sh $<TARGET_FILE:tactusd>
            $<TARGET_FILE:tactus_cli> ${PROJECT_SOURCE_DIR}/config)
  set_tests_properties(DaemonRealtimeUnderTsan PROPERTIES LABELS "tsan;e2e" SKIP_RETURN_CODE 77
                       TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# scripts/sweep_slurm.sh on a single-node Slurm that the test starts in a
# temporary directory: the merged sweep.json against a local sweep. Label slurm
# only; it exits 77 (skipped) unless `scripts/bootstrap.sh --slurm` installed
# Slurm and munge, so the default run passes without them.
add_test(NAME SlurmSweep
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:tactus_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmSweep PROPERTIES LABELS "slurm" SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)

# The tests' own helper scripts (dmc_proxy.py, lcm_flood.py, the Slurm test's JSON checks)
# run `python3`: the project's environment, where it is made.
get_filename_component(TACTUS_PYTHON_BIN ${TACTUS_PYTHON} DIRECTORY)
get_property(tactus_apps_tests DIRECTORY PROPERTY TESTS)
foreach(t ${tactus_apps_tests})
  set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "PATH=${TACTUS_PYTHON_BIN}:$ENV{PATH}")
endforeach()
