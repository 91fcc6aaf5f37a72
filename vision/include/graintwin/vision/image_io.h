// Reading and writing images with clear errors for bad files.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace graintwin::vision {

// Reads an 8-bit BGR image. Throws InputError naming the file when it is missing, unreadable,
// empty (zero bytes or zero pixels) or truncated (a PNG without its IEND chunk, a JPEG without
// its end-of-image marker), or not an image at all. Grey images are returned as BGR.
cv::Mat loadImage(const std::string& path);

// Encodes `image` in the format given by the path's extension (.png, .jpg, .tif, ...) and
// writes it atomically (temporary file + rename). Throws Error when encoding fails.
void writeImageAtomically(const std::string& path, const cv::Mat& image);

// Throws InputError unless `image` is `expected` in size ("wrong size against the manifest").
void requireImageSize(const cv::Mat& image, cv::Size expected, const std::string& what);

}  // namespace graintwin::vision
