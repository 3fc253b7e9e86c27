cmake_minimum_required(VERSION 3.25)
project(tactus VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Real-time controller for dexterous manipulation with touch")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TACTUS_BUILD_TESTS "Build the unit and integration tests" ON)
option(TACTUS_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(TACTUS_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(TACTUS_TSAN "Build with ThreadSanitizer (tests/apps/daemon_tsan_test.sh)" OFF)

# Binaries that do not depend on where the tree was cloned or built: the debug
# info and __FILE__ name sources relative to the source and build trees (run gdb
# from the source tree, or `directory` it). The same sources and compiler then give
# the same tactus binary in any clone, so results/ data measured in one clone is
# fresh in another (docs/results-data.md).
add_compile_options(-ffile-prefix-map=${CMAKE_SOURCE_DIR}/=)
if(NOT CMAKE_BINARY_DIR MATCHES "^${CMAKE_SOURCE_DIR}/")
  add_compile_options(-ffile-prefix-map=${CMAKE_BINARY_DIR}/=build/)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(TactusHelpers)

# Where the installed (or in-tree) models and config live; apps use this as
# the default search root so that `tactus` works from any directory (the source
# tree is compiled in relative to each executable: tactus_add_app).
set(TACTUS_SOURCE_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(TACTUS_INSTALL_DATA_DIR ${CMAKE_INSTALL_FULL_DATADIR}/tactus)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)

# The project's one Python environment (scripts/bootstrap.sh makes .venv), for every Python
# test and tool; python3 where it has not been made (those tests then say so).
if(EXISTS ${PROJECT_SOURCE_DIR}/.venv/bin/python)
  set(TACTUS_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python)
else()
  find_program(TACTUS_PYTHON python3 REQUIRED)
endif()

# The layers are static libraries that the Python bindings (apps/python) link into a shared
# module, so their code is position-independent (on x86-64 the cost is within noise).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_subdirectory(src)
add_subdirectory(apps)

if(TACTUS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

install(DIRECTORY include/tactus DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tactus/config)
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tactus/models)
install(PROGRAMS scripts/tactus_report.py scripts/tactus_client.py DESTINATION ${CMAKE_INSTALL_DATADIR}/tactus/scripts)
install(EXPORT tactusTargets NAMESPACE tactus:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tactus)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/tactusConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tactusConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tactus)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tactusConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tactusConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/tactusConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tactus)
