// 8-bit PNG and baseline JPEG decoded with libpng and libjpeg to the pixels OpenCV's
// cv::IMREAD_COLOR gives, so most lab frames never load the OpenCV plugin.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace graintwin::imageio {

// 8-bit BGR pixels, or nullopt when the bytes are not a PNG or JPEG this path decodes exactly
// as OpenCV does (other bit depths, gamma or colour-profile chunks, EXIF, CMYK, progressive
// decoding errors...): the caller then asks OpenCV.
std::optional<cv::Mat> decodePngOrJpeg(const std::vector<unsigned char>& bytes);

}  // namespace graintwin::imageio
