// Uneven lighting: a smooth illumination field fitted to the backdrop, divided out.
#pragma once

#include <opencv2/core.hpp>

namespace graintwin::vision {

// Fits a 2-D polynomial of `degree` to `grey` (CV_32F) over the pixels where `weight_mask` is
// non-zero (subsampled), returns the fitted field at every pixel (CV_32F).
cv::Mat fitIllumination(const cv::Mat& grey, const cv::Mat& weight_mask, int degree);

}  // namespace graintwin::vision
