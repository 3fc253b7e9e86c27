tactus_add_test(tactus_haptics_test
  SOURCES sensor_test.cc contact_test.cc slip_check_test.cc
  DEPS tactus::haptics tactus::fuzzy tactus::contact)

tactus_add_test(tactus_haptics_no_alloc_test
  SOURCES no_alloc_test.cc
  DEPS tactus::haptics tactus::fuzzy tactus_test_support)

# The pads as the controller sees them vs. the simulated sensor (tactus::sim).
tactus_add_test(tactus_haptics_sim_consistency_test
  SOURCES sim_consistency_test.cc contact_fit_test.cc
  DEPS tactus::haptics tactus::sim)
