// The top edge of a segmented region, column by column, at sub-pixel precision.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace graintwin::vision {

struct EdgePoint {
  double u = 0;  // px, column (pixel centre)
  double v = 0;  // px, row of the edge (sub-pixel; 0.5 level of the material fraction)
};

// For each column of `mask` with material: the topmost material pixel, refined to where
// `fraction` crosses 0.5 between it and the pixels above. Columns without material are skipped.
std::vector<EdgePoint> topEdge(const cv::Mat& mask, const cv::Mat& fraction);
// The same for the lowest material pixel (the bottom edge).
std::vector<EdgePoint> bottomEdge(const cv::Mat& mask, const cv::Mat& fraction);

}  // namespace graintwin::vision
