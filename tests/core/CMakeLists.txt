graintwin_add_test(test_core
  SOURCES test_config.cpp test_flank_fit.cpp test_atomic_file.cpp
  LIBS graintwin::core)
