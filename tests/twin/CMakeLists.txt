if(NOT TARGET graintwin_twin)
  return()
endif()
# test_twin_slump.cpp runs the small rig three times (about a minute on one core);
# test_recording_checks.cpp opens copies of the bundled slump-small example (seconds) and twins
# one record twice, from two current directories (about 30 s);
# test_drum_mesh_warnings.cpp builds the drum rig's scene with an STL wall (no run).
graintwin_add_test(test_twin
  SOURCES
    test_rig_selection.cpp
    test_render_view.cpp
    test_twin_slump.cpp
    test_drum_mesh_warnings.cpp
    test_drum_view.cpp
    test_drum_prediction.cpp
    test_recording_checks.cpp
  LIBS graintwin::twin ${HDF5_C_LIBRARIES})
# test_recording_checks.cpp edits a record into the form older versions wrote.
target_include_directories(test_twin PRIVATE ${HDF5_C_INCLUDE_DIRS})

# The scatter, stated (issue 19): one recording (mu_s 0.3, seed 3) twinned with 8 replicates
# each of the same parameters, mu_s 0.6 and mu_r 0.005 (per case the recording and 8 small-rig
# runs, about 45 s of CPU, two side by side: ~25 s on 2 free cores). Label: replicates
# (ctest -L replicates). scripts/replicates-full.sh runs it with 16 replicates.
add_executable(test_twin_replicates test_twin_replicates.cpp)
target_link_libraries(test_twin_replicates PRIVATE graintwin_test_main graintwin::twin)
target_compile_definitions(test_twin_replicates PRIVATE GRAINTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_twin_replicates WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS replicates ENVIRONMENT "GOMP_SPINCOUNT=1000")

# graintwin twin over a folder of recordings (two runs of the bundled example, ~25 s).
if(TARGET graintwin)
  add_test(NAME twin_cli_folder
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_folder.sh $<TARGET_FILE:graintwin> ${PROJECT_SOURCE_DIR})
  # The drum twin on the real GranuDrum photo at a CI size (grains 4x, 1 s of turning).
  add_test(NAME twin_cli_drum
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_drum.sh $<TARGET_FILE:graintwin> ${PROJECT_SOURCE_DIR})
  # make-synthetic refuses a rig it cannot record (under a second).
  add_test(NAME make_synthetic_cli_errors
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_synthetic_errors.sh $<TARGET_FILE:graintwin> ${PROJECT_SOURCE_DIR})
  # make-synthetic replaces an earlier recording whole and refuses other folders (~10 s).
  add_test(NAME make_synthetic_cli_folder
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_synthetic_folder.sh $<TARGET_FILE:graintwin> ${PROJECT_SOURCE_DIR})
  # The bundled synthetic recordings are what this engine makes from their READMEs' commands
  # (~6 s and ~20 s). Other instruction sets round differently (docs/performance.md, Knobs), so
  # only the portable build, which made them, is checked.
  if(GRAINTWIN_CPU STREQUAL "baseline")
    foreach(example slump-small-synthetic hopper-small-synthetic)
      add_test(NAME example_current_${example}
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/example_current.sh $<TARGET_FILE:graintwin>
                ${PROJECT_SOURCE_DIR} ${example})
    endforeach()
  endif()
endif()
