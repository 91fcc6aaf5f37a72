// The top and bottom edges of segmented regions, column by column, at sub-pixel precision.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/vision/segmentation.h"

namespace graintwin::vision {

struct EdgePoint {
  double u = 0;  // px, column (pixel centre)
  double v = 0;  // px, row of the edge (sub-pixel; 0.5 level of the material fraction)
};

// For each column of the kept regions (s.regions): the topmost material pixel (read off the
// outer contours, so no full-image scan), refined to where the material fraction crosses 0.5
// between it and the pixels above. Columns without material are skipped; sorted by column.
std::vector<EdgePoint> topEdge(const Segmentation& s);
// The same for the lowest material pixel (the bottom edge).
std::vector<EdgePoint> bottomEdge(const Segmentation& s);

}  // namespace graintwin::vision
