# Command-line checks of the graintwin program against hand-computed values.

# Rumpf inversion (seed Eq. 3, Fig. 4 inputs): sigma = 1 kPa, voidage 0.45, d = 5 mm, h = 0.1 um
# gives F = sigma eps/(1-eps) d^2 = 0.0204545 N and C_e = F/(pi d h) = 1.30218e7 J/m^3.
add_test(NAME cli_cohesion_estimate
  COMMAND graintwin cohesion-estimate --tensile-kpa 1 --voidage 0.45 --diameter-mm 5 --overlap-um 0.1)
set_tests_properties(cli_cohesion_estimate PROPERTIES
  PASS_REGULAR_EXPRESSION "\"cohesion_energy_density_j_m3\": 1\\.30218e\\+07")

# A voidage outside (0, 1) is bad input: exit code 2 and the option named.
add_test(NAME cli_cohesion_estimate_bad_voidage
  COMMAND graintwin cohesion-estimate --tensile-kpa 1 --voidage 1.5 --diameter-mm 5 --overlap-um 0.1)
set_tests_properties(cli_cohesion_estimate_bad_voidage PROPERTIES
  PASS_REGULAR_EXPRESSION "'--voidage': expected a finite number in \\(0, 1\\), found 1\\.5")

# bench dense10k: the LIGGGHTS bed (bench/data) loaded as it is keeps its ~20,588 contacts
# (coordination 4.1) at rest, and the bench line reports them.
add_test(NAME cli_bench_dense_bed
  COMMAND graintwin bench --case dense10k --threads 1 --steps 20 --quiet)
set_tests_properties(cli_bench_dense_bed PROPERTIES
  PASS_REGULAR_EXPRESSION "case=dense10k particles=10000 threads=1 steps=20 .* contacts=205[0-9][0-9] coordination=4\\.1[0-9]")

# Bad numbers and paths on the command line exit with code 2 naming the option (scripts sourcing
# cli_expect.sh; each a few seconds): non-finite cohesion inputs and results; vision's numeric
# options (finite, in range, inside the image); column_failed from the manifest's
# [rig.fill] height_mm; a file as a rig run's output folder; --threads of twin / make-synthetic;
# make-synthetic's camera options (finite, in the ranges of docs/twin.md); a gap in the frames
# and a truncated frame refused alike by ingest and the twin (the gap by vision video too),
# inspect of a missing file (cli_recording_checks). README.md's command list holds every
# subcommand of --help (cli_readme_commands); one run per output folder for twin,
# make-synthetic and the rigs (cli_output_lock); a rig's bad --set value and implausible
# dimensions (cli_rig_inputs); twin's default --rigs-dir (cli_rigs_dir); the twin's and
# make-synthetic's warnings before the run, phase ends and frame_count (cli_twin_warnings);
# vision's refusals of the wrong kind of image and a folder of photos (cli_vision_refusals).
foreach(script cli_cohesion_finite cli_vision_numbers cli_vision_column_failed
               cli_output_not_directory cli_threads_range cli_synthetic_numbers
               cli_recording_checks cli_readme_commands cli_output_lock cli_rig_inputs
               cli_rigs_dir cli_twin_warnings cli_vision_refusals)
  add_test(NAME ${script}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:graintwin> ${PROJECT_SOURCE_DIR})
endforeach()

# The huge-page heap request (app/huge_page_heap.h), compiled into a test of its own.
graintwin_add_test(test_app_huge_page_heap
  SOURCES test_huge_page_heap.cpp ${PROJECT_SOURCE_DIR}/app/huge_page_heap.cpp)
target_include_directories(test_app_huge_page_heap PRIVATE ${PROJECT_SOURCE_DIR}/app)

# The twin's and make-synthetic's phase progress (app/twin_progress.h), on a string stream.
graintwin_add_test(test_app_twin_progress
  SOURCES test_twin_progress.cpp ${PROJECT_SOURCE_DIR}/app/twin_progress.cpp
          ${PROJECT_SOURCE_DIR}/app/progress_line.cpp
  LIBS graintwin::twin)
target_include_directories(test_app_twin_progress PRIVATE ${PROJECT_SOURCE_DIR}/app)
