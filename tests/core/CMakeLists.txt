graintwin_add_test(test_core
  SOURCES test_config.cpp test_flank_fit.cpp test_atomic_file.cpp test_discharge.cpp
          test_output_folder_lock.cpp
  LIBS graintwin::core)
