if(NOT TARGET graintwin_twin)
  return()
endif()
# test_twin_slump.cpp runs the small rig three times (about a minute on one core).
graintwin_add_test(test_twin
  SOURCES
    test_rig_selection.cpp
    test_render_view.cpp
    test_twin_slump.cpp
  LIBS graintwin::twin)
