// Image bytes to pixels and back, as OpenCV's imdecode / imencode do, without loading OpenCV's
// imgcodecs at start-up (imageio/CMakeLists.txt).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace graintwin::imageio {

enum class Decode {
  colour,     // 8-bit BGR, as cv::IMREAD_COLOR (grey replicated, alpha dropped, EXIF turned)
  unchanged,  // as stored (depth, channels), as cv::IMREAD_UNCHANGED
};

// The pixels of `bytes` (an image file's content), or an empty Mat when they are no image
// OpenCV can decode. 8-bit PNG and baseline JPEG without EXIF decode here (libpng, libjpeg),
// to the same pixels; the rest goes through the OpenCV plugin. Throws Error when the plugin is
// needed and cannot be loaded.
cv::Mat decodeImage(const std::vector<unsigned char>& bytes, Decode mode);

// The file bytes of `image` in the format of `ext` (".png", ".jpg", ...; PNG at compression
// level 6), by OpenCV (the plugin). Throws Error when it cannot encode.
std::vector<unsigned char> encodeImage(const std::string& ext, const cv::Mat& image);

// Whether the OpenCV plugin has been loaded in this process (for the start-up tests).
bool openCvIoLoaded();

}  // namespace graintwin::imageio
