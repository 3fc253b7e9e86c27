# Helpers that keep every layer's CMake to a few lines.

# Warnings for our own targets (never for third-party code).
function(tactus_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
    -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
  if(TACTUS_SANITIZE)
    # No vptr check: with it, GCC 12 hands LCM's C++ subscription callback a
    # bad user pointer (lcm-cpp-impl.hpp's cb_func gets 0x1), so every LCM test
    # crashes. Leaks inside libOSMesa: tests/lsan.supp (LSAN_OPTIONS).
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize=vptr
                                             -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize=vptr)
  endif()
  if(TACTUS_TSAN)
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  endif()
endfunction()

# tactus_add_layer(<layer> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates the library tactus_<layer>, aliased tactus::<layer>, with its public
# headers under include/tactus/<layer>/.
function(tactus_add_layer layer)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target tactus_${layer})
  add_library(${target} ${ARG_SOURCES})
  add_library(tactus::${layer} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer}
                                             POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  tactus_set_warnings(${target})
  install(TARGETS ${target} EXPORT tactusTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# tactus_add_test(<name> SOURCES ... DEPS ... [LABELS ...])
# One gtest executable, its cases discovered into ctest. Tests run from the
# source tree so that they can read config/ and models/.
function(tactus_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    TACTUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  tactus_set_warnings(${name})
  set(labels unit)
  if(ARG_LABELS)
    set(labels ${ARG_LABELS})
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${labels}"
    DISCOVERY_TIMEOUT 60)
endfunction()

# tactus_add_fuzzer(<name> TEST <ctest name> SECONDS <n> SOURCES ... [INCLUDES ...]
#                   [DEPENDS ...] [ARGS ...])
# A libFuzzer binary built with clang++ (whatever the main compiler is) with
# ASan/UBSan, and a ctest entry that runs it for a bounded time (label fuzz).
# Without a clang that ships libFuzzer the test reports itself skipped.
function(tactus_add_fuzzer name)
  cmake_parse_arguments(ARG "" "TEST;SECONDS;RUNS" "SOURCES;INCLUDES;DEPENDS;ARGS;DEFINES;LIBS" ${ARGN})
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(fuzz_cxx ${CMAKE_CXX_COMPILER})
  else()
    find_program(TACTUS_FUZZ_CXX NAMES clang++ clang++-19 clang++-18 clang++-17 clang++-16 clang++-15 clang++-14)
    set(fuzz_cxx ${TACTUS_FUZZ_CXX})
  endif()
  set(fuzz_ok FALSE)
  if(fuzz_cxx)
    execute_process(COMMAND ${fuzz_cxx} -print-file-name=libclang_rt.fuzzer-${CMAKE_SYSTEM_PROCESSOR}.a
                    OUTPUT_VARIABLE fuzz_rt OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(fuzz_rt AND EXISTS "${fuzz_rt}")
      set(fuzz_ok TRUE)
    endif()
  endif()
  if(NOT fuzz_ok)
    add_test(NAME ${ARG_TEST}
      COMMAND sh -c "echo '${ARG_TEST} skipped: no clang++ with libFuzzer (run scripts/bootstrap.sh)'; exit 77")
    set_tests_properties(${ARG_TEST} PROPERTIES LABELS "fuzz" SKIP_RETURN_CODE 77)
    return()
  endif()
  set(include_flags -I${PROJECT_SOURCE_DIR}/include)
  foreach(dir ${ARG_INCLUDES})
    list(APPEND include_flags -isystem ${dir})
  endforeach()
  set(define_flags)
  foreach(d ${ARG_DEFINES})
    list(APPEND define_flags -D${d})
  endforeach()
  set(bin ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_custom_command(OUTPUT ${bin}
    COMMAND ${fuzz_cxx} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined -Wall -Wextra ${define_flags} ${include_flags}
            ${ARG_SOURCES} ${ARG_LIBS} -o ${bin}
    DEPENDS ${ARG_SOURCES} ${ARG_DEPENDS}
    COMMENT "Building libFuzzer target ${name} with ${fuzz_cxx}"
    VERBATIM)
  add_custom_target(tactus_${name} ALL DEPENDS ${bin})
  # RUNS: a bounded count of inputs from a fixed seed; else SECONDS. The corpus folder in the
  # build tree keeps what earlier runs found, so later runs start further.
  if(ARG_RUNS)
    set(bound -runs=${ARG_RUNS} -seed=1)
  else()
    set(bound -max_total_time=${ARG_SECONDS})
  endif()
  add_test(NAME ${ARG_TEST}
    COMMAND ${bin} ${bound} -timeout=10 -rss_limit_mb=1024 ${ARG_ARGS})
  set_tests_properties(${ARG_TEST} PROPERTIES LABELS "fuzz" TIMEOUT 120)
endfunction()

# tactus_add_app(<target> [OUTPUT <name>] SOURCES ... DEPS ...)
# An installed program: warnings, the data roots its DataPath looks in
# (config::DataPath; the source tree relative to the executable), and the
# executable's name when it differs from the target's.
function(tactus_add_app target)
  cmake_parse_arguments(ARG "" "OUTPUT" "SOURCES;DEPS" ${ARGN})
  add_executable(${target} ${ARG_SOURCES})
  if(ARG_OUTPUT)
    set_target_properties(${target} PROPERTIES OUTPUT_NAME ${ARG_OUTPUT})
  endif()
  target_link_libraries(${target} PRIVATE ${ARG_DEPS})
  # The source tree as a path relative to the executable's directory, so that the
  # binary does not carry where it was built (results/ hashes it: docs/results-data.md).
  file(RELATIVE_PATH source_from_exe ${CMAKE_CURRENT_BINARY_DIR} ${TACTUS_SOURCE_DATA_DIR})
  if(source_from_exe STREQUAL "")
    set(source_from_exe ".")
  endif()
  target_compile_definitions(${target} PRIVATE
    TACTUS_SOURCE_DATA_DIR="${source_from_exe}"
    TACTUS_INSTALL_DATA_DIR="${TACTUS_INSTALL_DATA_DIR}")
  tactus_set_warnings(${target})
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
