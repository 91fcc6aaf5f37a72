add_executable(graintwin
  main.cpp
  cmd_bench.cpp
)
target_link_libraries(graintwin PRIVATE graintwin::core graintwin::sim graintwin::bench CLI11::CLI11)
