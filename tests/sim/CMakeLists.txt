# Cohesion: linear (EDEM V1) and capillary bridges.
graintwin_add_test(test_sim_cohesion
  SOURCES test_cohesion.cpp
  LIBS graintwin::sim)

# Clumped-sphere particles.
graintwin_add_test(test_sim_clumps
  SOURCES test_clumps.cpp
  LIBS graintwin::sim)

# Outputs (result.h5, VTK, CSV, summary.json), config errors and the sim command line.
graintwin_add_test(test_sim_output
  SOURCES test_output.cpp test_config_errors.cpp test_cli.cpp
  LIBS graintwin::sim ${HDF5_C_LIBRARIES})
target_include_directories(test_sim_output PRIVATE ${HDF5_C_INCLUDE_DIRS})
if(TARGET graintwin)
  add_dependencies(test_sim_output graintwin)
  target_compile_definitions(test_sim_output PRIVATE GRAINTWIN_BINARY="$<TARGET_FILE:graintwin>")
else()
  set_source_files_properties(test_cli.cpp PROPERTIES HEADER_FILE_ONLY ON)
endif()
