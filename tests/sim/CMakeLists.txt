tactus_add_test(sim_unit_test SOURCES servo_test.cc pads_test.cc sim_model_test.cc DEPS tactus::sim)
tactus_add_test(sim_bench_test SOURCES sim_bench_test.cc DEPS tactus::sim tactus_test_support)
# White-box: the ODE message routing lives in a private header of src/sim.
tactus_add_test(sim_ode_test SOURCES ode_messages_test.cc DEPS tactus::sim PkgConfig::ODE)
target_include_directories(sim_ode_test PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
tactus_add_test(sim_link_collision_test SOURCES link_collision_test.cc
                DEPS tactus::sim tactus_test_support)
