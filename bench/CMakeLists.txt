# Benchmarks print figures (graintwin bench); they are not pass/fail tests.
add_library(graintwin_bench STATIC
  bench_cases.cpp
  settle_bed.cpp
  bed_csv.cpp
  slump_bench.cpp
  hopper_bench.cpp
)
add_library(graintwin::bench ALIAS graintwin_bench)
target_include_directories(graintwin_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graintwin_bench PUBLIC graintwin::sim PRIVATE OpenMP::OpenMP_CXX)
# slump60 and hopper20k read the bundled rig and material files.
target_compile_definitions(graintwin_bench PRIVATE GRAINTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
