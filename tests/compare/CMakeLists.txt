graintwin_add_test(test_compare
  SOURCES test_force_alignment.cpp test_metrics.cpp test_tolerances.cpp
  LIBS graintwin::compare)
