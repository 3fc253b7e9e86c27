# tactus_native: the in-process Python bindings (pybind11, Debian pybind11-dev), built
# against the project's Python (.venv) into build/python, which the bootstrap puts on the
# environment's path (docs/python.md, "In-process bindings"). Skipped without pybind11.
set(PYTHON_EXECUTABLE ${TACTUS_PYTHON})
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: the Python bindings (tactus_native) are not built")
  return()
endif()
pybind11_add_module(tactus_native tactus_native.cc)
target_link_libraries(tactus_native PRIVATE tactus::app tactus::kinematics tactus::planning tactus::fuzzy
                                            tactus::config)
target_compile_definitions(tactus_native PRIVATE
  TACTUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TACTUS_INSTALL_DATA_DIR="${TACTUS_INSTALL_DATA_DIR}")
set_target_properties(tactus_native PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
set_property(GLOBAL PROPERTY TACTUS_NATIVE_DIR ${PROJECT_BINARY_DIR}/python)
