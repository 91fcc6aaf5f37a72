graintwin_add_test(test_vision
  SOURCES
    scenes.cpp
    drawn_photos.cpp
    test_base_detection.cpp
    test_image_io.cpp
    test_camera_config.cpp
    test_renderer.cpp
    test_scale_targets.cpp
    test_pile_accuracy.cpp
    test_segmentation_robustness.cpp
    test_hopper.cpp
    test_drum.cpp
    test_drum_photos.cpp
    test_video.cpp
    test_example_dataset.cpp
    test_image_codec.cpp
  LIBS graintwin::vision opencv_imgcodecs opencv_videoio)

# The `graintwin vision` sub-commands, tested through CLI11 without the rest of the app (which
# also needs sim): app/cmd_vision.cpp is compiled into this test.
graintwin_add_test(test_vision_cli
  SOURCES test_cli.cpp scenes.cpp drawn_photos.cpp ${PROJECT_SOURCE_DIR}/app/cmd_vision.cpp
          ${PROJECT_SOURCE_DIR}/app/vision_batch.cpp
  LIBS graintwin::vision CLI11::CLI11 OpenMP::OpenMP_CXX)
target_include_directories(test_vision_cli PRIVATE ${PROJECT_SOURCE_DIR}/app)
