add_executable(graintwin
  main.cpp
  openmp_wait_policy.cpp
  huge_page_heap.cpp
  startup_restart.cpp
  cmd_sim.cpp
  cmd_rig.cpp
  cmd_rig_small.cpp
  cmd_cor_search.cpp
  small_rig_outputs.cpp
  cmd_rig_hopper.cpp
  rig_outputs.cpp
  progress_line.cpp
  stop_signal.cpp
  run_control.cpp
  rig_session.cpp
  cmd_bench.cpp
  output_directory.cpp
  cmd_cohesion.cpp
  cmd_ingest.cpp
  cmd_vision.cpp
  vision_batch.cpp
  vision_bench.cpp
  cmd_twin.cpp
  twin_progress.cpp
  cmd_calibrate.cpp
  cmd_diagnose.cpp
)
target_link_libraries(graintwin PRIVATE graintwin::core graintwin::sim graintwin::bench graintwin::ingest graintwin::vision graintwin::twin graintwin::calibrate graintwin::diagnose CLI11::CLI11 OpenMP::OpenMP_CXX)

# `cmake --install build --prefix PREFIX`: PREFIX/bin/graintwin with the bundled rigs, meshes
# and materials in PREFIX/share/graintwin/datasets (twin's default --rigs-dir finds them
# there, twin/include/graintwin/twin/rig_selection.h).
install(TARGETS graintwin RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/datasets/rigs ${PROJECT_SOURCE_DIR}/datasets/meshes
                  ${PROJECT_SOURCE_DIR}/datasets/materials
        DESTINATION share/graintwin/datasets)
