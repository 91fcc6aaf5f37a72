graintwin_add_test(test_compare
  SOURCES test_force_alignment.cpp test_metrics.cpp test_tolerances.cpp test_report.cpp
    test_observables_io.cpp test_replicates.cpp test_family_verdict.cpp test_drum_metrics.cpp
    report_fixture.cpp
  LIBS graintwin::compare)
# Files the tests write go here, whatever directory the binary is run from.
target_compile_definitions(test_compare PRIVATE
  GRAINTWIN_COMPARE_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/compare_test_out")

# The report in headless Chromium: a plain program (exit 77 = skipped: chromium missing).
add_executable(test_compare_render test_report_render.cpp report_fixture.cpp)
target_link_libraries(test_compare_render PRIVATE graintwin::compare)
target_compile_definitions(test_compare_render PRIVATE
  GRAINTWIN_COMPARE_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/report_artefacts")
add_test(NAME compare_report_renders_in_chromium COMMAND test_compare_render
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(compare_report_renders_in_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 540)  # 4 chromium runs of at most 120 s each
