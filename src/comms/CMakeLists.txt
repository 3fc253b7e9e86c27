# LCM interface (docs/interfaces.md): message types generated at build time from
# lcmtypes/*.lcm with lcm-gen, guarded decoding, command validation.
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN lcm-gen REQUIRED)

file(GLOB TACTUS_LCM_TYPES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lcmtypes/*.lcm)
set(TACTUS_LCM_GEN_DIR ${PROJECT_BINARY_DIR}/generated)
set(TACTUS_LCM_HEADERS)
set(TACTUS_LCM_PY)
foreach(type_file ${TACTUS_LCM_TYPES})
  get_filename_component(type_name ${type_file} NAME_WE)
  list(APPEND TACTUS_LCM_HEADERS ${TACTUS_LCM_GEN_DIR}/tactus_lcm/${type_name}.hpp)
  list(APPEND TACTUS_LCM_PY ${TACTUS_LCM_GEN_DIR}/python/tactus_lcm/${type_name}.py)
endforeach()
add_custom_command(
  OUTPUT ${TACTUS_LCM_HEADERS} ${TACTUS_LCM_PY}
  COMMAND ${LCM_GEN} -x --cpp-hpath ${TACTUS_LCM_GEN_DIR} ${TACTUS_LCM_TYPES}
  COMMAND ${LCM_GEN} -p --ppath ${TACTUS_LCM_GEN_DIR}/python ${TACTUS_LCM_TYPES}
  DEPENDS ${TACTUS_LCM_TYPES}
  COMMENT "lcm-gen: C++ and Python bindings for the tactus LCM types")
add_custom_target(tactus_lcm_types DEPENDS ${TACTUS_LCM_HEADERS} ${TACTUS_LCM_PY})

tactus_add_layer(comms
  SOURCES command_codec.cc lcm_node.cc udpm_receiver.cc
  PUBLIC_DEPS tactus::control PkgConfig::LCM)
add_dependencies(tactus_comms tactus_lcm_types)
# Generated code is not ours to warn about: a SYSTEM include.
target_include_directories(tactus_comms SYSTEM PUBLIC $<BUILD_INTERFACE:${TACTUS_LCM_GEN_DIR}>)
install(DIRECTORY ${TACTUS_LCM_GEN_DIR}/python/tactus_lcm DESTINATION ${CMAKE_INSTALL_DATADIR}/tactus/python)

# Java types for lcm-spy (docs/interfaces.md, "Inspecting with lcm-spy"): built when a JDK
# and Debian's lcm.jar are there (scripts/bootstrap.sh --java installs liblcm-java and a
# headless JDK); build/generated/java/tactus_lcm.jar, started by scripts/lcm-spy.sh.
find_package(Java COMPONENTS Development QUIET)
find_file(TACTUS_LCM_JAR lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH)
if(Java_FOUND AND TACTUS_LCM_JAR)
  set(TACTUS_LCM_JAVA_DIR ${TACTUS_LCM_GEN_DIR}/java)
  set(TACTUS_LCM_TYPES_JAR ${TACTUS_LCM_JAVA_DIR}/tactus_lcm.jar)
  set(TACTUS_LCM_JAVA_SOURCES)
  foreach(type_file ${TACTUS_LCM_TYPES})
    get_filename_component(type_name ${type_file} NAME_WE)
    list(APPEND TACTUS_LCM_JAVA_SOURCES ${TACTUS_LCM_JAVA_DIR}/src/tactus_lcm/${type_name}.java)
  endforeach()
  add_custom_command(
    OUTPUT ${TACTUS_LCM_TYPES_JAR}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${TACTUS_LCM_JAVA_DIR}/src ${TACTUS_LCM_JAVA_DIR}/classes
    COMMAND ${LCM_GEN} -j --jpath ${TACTUS_LCM_JAVA_DIR}/src ${TACTUS_LCM_TYPES}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${TACTUS_LCM_JAVA_DIR}/classes
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${TACTUS_LCM_JAR} -d ${TACTUS_LCM_JAVA_DIR}/classes
            ${TACTUS_LCM_JAVA_SOURCES}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${TACTUS_LCM_TYPES_JAR} -C ${TACTUS_LCM_JAVA_DIR}/classes .
    DEPENDS ${TACTUS_LCM_TYPES}
    COMMENT "lcm-gen: Java types for lcm-spy"
    VERBATIM)
  add_custom_target(tactus_lcm_java ALL DEPENDS ${TACTUS_LCM_TYPES_JAR})
  set_property(GLOBAL PROPERTY TACTUS_LCM_TYPES_JAR ${TACTUS_LCM_TYPES_JAR})
endif()
