tactus_add_test(kinematics_test
  SOURCES model_test.cc fk_test.cc ik_test.cc drive_test.cc bench_test.cc realtime_test.cc
          zero_offset_calibration_test.cc
  DEPS tactus::kinematics tactus_test_support)
