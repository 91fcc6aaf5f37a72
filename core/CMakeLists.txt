add_library(graintwin_core
  src/error.cpp
  src/config.cpp
  src/atomic_file.cpp
  src/output_folder_lock.cpp
  src/utc_time.cpp
  src/pile_profile.cpp
  src/flank_fit.cpp
  src/drained_angle.cpp
  src/state_hash.cpp
  src/sha256.cpp
  src/signal_filters.cpp
  src/onset_detection.cpp
  src/discharge_analysis.cpp
  src/frame_numbering.cpp
  src/student_t.cpp
)
add_library(graintwin::core ALIAS graintwin_core)
target_include_directories(graintwin_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graintwin_core PUBLIC nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus)
