# graintwin::vision: camera model, segmentation, pile/drum/hopper measurement from images and
# video, and the sphere renderer that makes synthetic recordings. Depends on core and imageio
# only (never on sim or ingest: the renderer takes plain arrays of spheres).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d aruco)

add_library(graintwin_vision
  src/image_io.cpp
  src/plane_mapping.cpp
  src/camera_config.cpp
  src/undistorter.cpp
  src/scale_targets.cpp
  src/segmentation.cpp
  src/illumination.cpp
  src/top_edge.cpp
  src/base_detection.cpp
  src/image_kind.cpp
  src/pile_image.cpp
  src/hopper.cpp
  src/drum.cpp
  src/line_fit.cpp
  src/frame_source.cpp
  src/motion_onset.cpp
  src/video_analysis.cpp
  src/recording_writer.cpp
  src/renderer.cpp
  src/render_effects.cpp
  src/overlay.cpp
  src/observables_json.cpp
)
add_library(graintwin::vision ALIAS graintwin_vision)
target_include_directories(graintwin_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(graintwin_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# Image files and video through graintwin::imageio: OpenCV's imgcodecs and videoio are loaded
# only when a file needs them (imageio/CMakeLists.txt), not at every start.
target_link_libraries(graintwin_vision PUBLIC graintwin::core graintwin::imageio
  opencv_core opencv_imgproc opencv_calib3d opencv_aruco)

# Benchmark: ms per 1920x1080 frame on one core (figures, not pass/fail).
add_executable(bench_vision bench/bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE graintwin::vision)

# Re-renders the synthetic slump example in datasets/examples/slump-synthetic/frames.
add_executable(render_slump_example tools/render_slump_example.cpp)
target_link_libraries(render_slump_example PRIVATE graintwin::vision)
