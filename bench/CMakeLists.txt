# Benchmarks print figures (graintwin bench); they are not pass/fail tests.
add_library(graintwin_bench STATIC
  bench_cases.cpp
  settle_bed.cpp
)
add_library(graintwin::bench ALIAS graintwin_bench)
target_include_directories(graintwin_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graintwin_bench PUBLIC graintwin::sim PRIVATE OpenMP::OpenMP_CXX)
