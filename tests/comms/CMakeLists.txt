tactus_add_test(comms_test SOURCES wire_test.cc command_codec_test.cc lcm_node_test.cc udpm_receiver_test.cc
  DEPS tactus::comms tactus_test_support)

# libFuzzer on the command handler (decode, checks, sequence, ack), built with
# clang beside the main compiler, run for a bounded time (skipped without clang).
set(TACTUS_COMMAND_FUZZ_SECONDS 15 CACHE STRING "How long the command fuzz test runs")
tactus_add_fuzzer(command_fuzzer TEST comms.command_fuzz SECONDS ${TACTUS_COMMAND_FUZZ_SECONDS}
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/command_fuzzer.cc
          ${PROJECT_SOURCE_DIR}/src/comms/command_codec.cc
          ${PROJECT_SOURCE_DIR}/src/control/command.cc
  INCLUDES ${PROJECT_BINARY_DIR}/generated /usr/include/eigen3
  DEPENDS tactus_lcm_types
  ARGS -max_len=2048)
