# Outputs of a run (result.h5, VTK, CSV, summary.json), part of graintwin::sim. HDF5 stays
# private: no public sim header includes it.
target_sources(graintwin_sim PRIVATE
  ../config_file.cpp  # reading a config file in full, with located errors (for the CLI)
  def_json.cpp
  h5_util.cpp
  result_writer.cpp
  run_summary.cpp
  wall_mesh.cpp
  vtk_writer.cpp
  number_format.cpp
  csv_writer.cpp
  run_outputs.cpp
  snapshot_journal.cpp
)
if(TARGET hdf5::hdf5)
  target_link_libraries(graintwin_sim PRIVATE hdf5::hdf5)
else()
  target_include_directories(graintwin_sim PRIVATE ${HDF5_C_INCLUDE_DIRS})
  target_link_libraries(graintwin_sim PRIVATE ${HDF5_C_LIBRARIES})
endif()
target_compile_definitions(graintwin_sim PRIVATE ${HDF5_C_DEFINITIONS})
