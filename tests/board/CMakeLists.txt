tactus_add_test(tactus_board_test
  SOURCES dmc_codec_test.cc fake_board_test.cc dmc_interpreter_test.cc axis_map_test.cc
          galil_tcp_board_test.cc
  DEPS tactus::board)

# libFuzzer target for the codec and interpreter, built with clang whatever
# the main compiler is, and run by ctest for a bounded time. Without a clang
# that has libFuzzer the test is reported as skipped (bootstrap installs it).
set(TACTUS_FUZZ_SECONDS 20 CACHE STRING "How long the board fuzz test runs")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
tactus_add_fuzzer(dmc_fuzzer TEST board.dmc_fuzz SECONDS ${TACTUS_FUZZ_SECONDS}
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/dmc_fuzzer.cc
          ${PROJECT_SOURCE_DIR}/src/board/types.cc
          ${PROJECT_SOURCE_DIR}/src/board/dmc_codec.cc
          ${PROJECT_SOURCE_DIR}/src/board/dmc_interpreter.cc
          ${PROJECT_SOURCE_DIR}/src/board/motion_generator.cc
          ${PROJECT_SOURCE_DIR}/src/board/fake_board.cc
  ARGS -max_len=4096 ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus)

# The client side: arbitrary replies to GalilTcpBoard from a loopback stand-in board, for a
# bounded count of inputs (label fuzz; docs/reliability.md has the counts).
set(TACTUS_REPLY_FUZZ_RUNS 20000 CACHE STRING "How many inputs the board-reply fuzz test runs")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/reply_fuzz_corpus)
tactus_add_fuzzer(reply_fuzzer TEST board.reply_fuzz RUNS ${TACTUS_REPLY_FUZZ_RUNS}
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/reply_fuzzer.cc
          ${PROJECT_SOURCE_DIR}/src/board/galil_tcp_board.cc
          ${PROJECT_SOURCE_DIR}/src/board/dmc_codec.cc
          ${PROJECT_SOURCE_DIR}/src/board/types.cc
          ${PROJECT_SOURCE_DIR}/src/board/socket_util.cc
  INCLUDES ${PROJECT_SOURCE_DIR}/src/board
  ARGS -max_len=4096 ${CMAKE_CURRENT_BINARY_DIR}/reply_fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/reply_corpus)

# Its own binary: it replaces the global operator new to count allocations.
tactus_add_test(tactus_board_no_alloc_test
  SOURCES no_alloc_test.cc
  DEPS tactus::board)
