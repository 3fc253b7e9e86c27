tactus_add_layer(kinematics
  SOURCES puma560_model.cc forward_kinematics.cc subproblems.cc inverse_kinematics.cc
          drive.cc bench.cc zero_offset_calibration.cc
  PUBLIC_DEPS tactus::core
  PRIVATE_DEPS tactus::config urdfdom::urdfdom_model)
