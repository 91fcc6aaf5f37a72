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
    test_recording_checks.cpp
  LIBS graintwin::twin ${HDF5_C_LIBRARIES})
# test_recording_checks.cpp edits a record into the form older versions wrote.
target_include_directories(test_twin PRIVATE ${HDF5_C_INCLUDE_DIRS})

# graintwin twin over a folder of recordings (two runs of the bundled example, ~25 s).
if(TARGET graintwin)
  add_test(NAME twin_cli_folder
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_folder.sh $<TARGET_FILE:graintwin> ${PROJECT_SOURCE_DIR})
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
