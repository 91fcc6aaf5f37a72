# Small generators for the data sets under datasets/ (not installed).
add_executable(make_drum_mesh make_drum_mesh.cpp)
target_link_libraries(make_drum_mesh PRIVATE graintwin::sim)
