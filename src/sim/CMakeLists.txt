# ODE ships only a pkg-config file. GLOBAL: the tests link tactus::sim, whose
# static archive carries the ODE link dependency into their directories.
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET GLOBAL ode)
find_package(assimp REQUIRED)
tactus_add_layer(sim
  SOURCES sim_model.cc servo.cc pads.cc arm_model.cc ode_support.cc sim_bench.cc link_shapes.cc link_collisions.cc
          sim_board.cc galil_sim_server.cc
  PUBLIC_DEPS tactus::kinematics tactus::board
  PRIVATE_DEPS tactus::config PkgConfig::ODE assimp::assimp urdfdom::urdfdom_model)
