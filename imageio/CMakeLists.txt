# graintwin::imageio: image and video files without OpenCV's imgcodecs and videoio at start-up.
# Those two pull in about 220 shared libraries (GDAL, GDCM, FFmpeg, GStreamer, ...) that take
# longer to load than a vision command takes to run. 8-bit PNG and JPEG frames are decoded here
# with libpng and libjpeg; everything else (other formats, encoding, video) goes through
# libgraintwin_opencv_io.so, a plugin linked to imgcodecs and videoio and loaded on first use
# (src/opencv_io_loader.cpp says where it is looked for). Depends on core only.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs videoio)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)

add_library(graintwin_opencv_io MODULE src/opencv_io_plugin.cpp)
target_include_directories(graintwin_opencv_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(graintwin_opencv_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(graintwin_opencv_io PRIVATE opencv_core opencv_imgcodecs opencv_videoio)

add_library(graintwin_imageio
  src/image_codec.cpp
  src/png_jpeg_decode.cpp
  src/opencv_io_loader.cpp
  src/video_files.cpp
)
add_library(graintwin::imageio ALIAS graintwin_imageio)
target_include_directories(graintwin_imageio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(graintwin_imageio SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(graintwin_imageio PUBLIC graintwin::core opencv_core
  PRIVATE PNG::PNG JPEG::JPEG ${CMAKE_DL_LIBS})
include(GNUInstallDirs)
target_compile_definitions(graintwin_imageio PRIVATE
  GRAINTWIN_OPENCV_IO_BUILD="$<TARGET_FILE:graintwin_opencv_io>"
  GRAINTWIN_OPENCV_IO_INSTALL="${CMAKE_INSTALL_FULL_LIBDIR}/graintwin/$<TARGET_FILE_NAME:graintwin_opencv_io>")
add_dependencies(graintwin_imageio graintwin_opencv_io)  # every program that links it finds it
install(TARGETS graintwin_opencv_io LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/graintwin)
