# graintwin::twin: one recording in, one sim-versus-experiment report out (docs/twin.md).
if(NOT TARGET graintwin_compare)
  message(STATUS "twin: graintwin::compare not built; twin left out")
  return()
endif()
# Depends on sim, vision, ingest and compare (core <- sim, vision, ingest <- compare <- twin).
add_library(graintwin_twin
  src/experiment_source.cpp
  src/background_frame.cpp
  src/rig_selection.cpp
  src/render_view.cpp
  src/slump_capture.cpp
  src/pile_vision.cpp
  src/side_observables.cpp
  src/replicate_runs.cpp
  src/twin_steps.cpp
  src/twin_run.cpp
  src/drum_view.cpp
  src/drum_twin.cpp
  src/drum_prediction.cpp
  src/synthetic.cpp
  src/hopper_twin.cpp
  src/synthetic_hopper.cpp
)
add_library(graintwin::twin ALIAS graintwin_twin)
target_include_directories(graintwin_twin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graintwin_twin PUBLIC graintwin::compare graintwin::sim graintwin::vision
  graintwin::ingest graintwin::core)
target_compile_definitions(graintwin_twin PRIVATE GRAINTWIN_DATA_DIR="${PROJECT_SOURCE_DIR}/datasets")
