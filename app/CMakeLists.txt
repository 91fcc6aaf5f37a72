add_executable(graintwin
  main.cpp
  cmd_sim.cpp
  cmd_rig.cpp
  cmd_rig_small.cpp
  cmd_cor_search.cpp
  small_rig_outputs.cpp
  cmd_rig_hopper.cpp
  rig_outputs.cpp
  progress_line.cpp
  stop_signal.cpp
  cmd_bench.cpp
  cmd_cohesion.cpp
  cmd_ingest.cpp
  cmd_vision.cpp
  cmd_twin.cpp
)
target_link_libraries(graintwin PRIVATE graintwin::core graintwin::sim graintwin::bench graintwin::ingest graintwin::vision graintwin::twin CLI11::CLI11)
