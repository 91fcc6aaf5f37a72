graintwin_add_test(test_vision
  SOURCES
    scenes.cpp
    test_image_io.cpp
    test_camera_config.cpp
    test_renderer.cpp
    test_scale_targets.cpp
    test_pile_accuracy.cpp
    test_segmentation_robustness.cpp
    test_hopper.cpp
    test_drum.cpp
    test_video.cpp
  LIBS graintwin::vision)
