tactus_add_test(config_test SOURCES section_reader_test.cc data_path_test.cc unknown_keys_test.cc
                DEPS tactus::config)
