graintwin_add_test(test_calibrate
  SOURCES test_parameter_space.cpp test_designs.cpp test_gaussian_process.cpp
    test_acquisition.cpp test_posterior.cpp test_identifiability.cpp test_calibration_loop.cpp
  LIBS graintwin::calibrate)
