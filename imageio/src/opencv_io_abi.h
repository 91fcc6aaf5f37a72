// The entry points of libgraintwin_opencv_io.so (opencv_io_plugin.cpp), looked up by name in
// opencv_io_loader.cpp. C linkage for the names; C++ types behind pointers (the plugin and the
// program share libstdc++ and libopencv_core). Errors come back as text, never as exceptions.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/imageio/video_files.h"

extern "C" {
using GtImdecode = bool (*)(const std::vector<unsigned char>* bytes, int flags, cv::Mat* out,
                            std::string* error);
using GtImencode = bool (*)(const std::string* ext, const cv::Mat* image,
                            const std::vector<int>* params, std::vector<unsigned char>* out,
                            std::string* error);
using GtOpenVideoReader = graintwin::imageio::VideoReader* (*)(const std::string* path);
using GtOpenVideoWriter = graintwin::imageio::VideoWriter* (*)(const std::string* path, int fourcc,
                                                               double fps, int width, int height);
}
