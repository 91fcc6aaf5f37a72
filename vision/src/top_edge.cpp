#include "graintwin/vision/top_edge.h"

#include "graintwin/core/error.h"

namespace graintwin::vision {
namespace {

// First material row of each column when scanning rows in `order` (+1 down, -1 up); -1 if none.
std::vector<int> firstRows(const cv::Mat& mask, int order) {
  std::vector<int> first(mask.cols, -1);
  int remaining = mask.cols;
  for (int k = 0; k < mask.rows && remaining > 0; ++k) {
    const int y = order > 0 ? k : mask.rows - 1 - k;
    const uchar* row = mask.ptr<uchar>(y);
    for (int x = 0; x < mask.cols; ++x)
      if (row[x] && first[x] < 0) first[x] = y, --remaining;
  }
  return first;
}

// Sub-pixel row where the fraction crosses 0.5 near `row`, approaching from outside the material
// (from above when `order` = +1). Searches a few pixels into the material.
double refine(const cv::Mat& fraction, int x, int row, int order) {
  const int limit = 4;
  auto f = [&](int y) {
    y = std::clamp(y, 0, fraction.rows - 1);
    return static_cast<double>(fraction.at<float>(y, x));
  };
  int y = row;
  // Step into the material until the fraction reaches 0.5 ...
  for (int k = 0; k < limit && f(y) < 0.5; ++k) y += order;
  // ... or back out while the pixel outside is still above 0.5.
  for (int k = 0; k < limit && f(y - order) >= 0.5 && y - order >= 0 && y - order < fraction.rows; ++k)
    y -= order;
  const double inside = f(y), outside = f(y - order);
  if (inside < 0.5 || outside >= 0.5 || inside == outside) return row - 0.5 * order;
  // Linear interpolation between pixel centres y - order (outside) and y (inside).
  const double t = (0.5 - outside) / (inside - outside);
  return (y - order) + order * t;
}

std::vector<EdgePoint> edge(const cv::Mat& mask, const cv::Mat& fraction, int order) {
  GT_ASSERT(mask.type() == CV_8U && fraction.type() == CV_32F && mask.size() == fraction.size());
  const std::vector<int> first = firstRows(mask, order);
  std::vector<EdgePoint> out;
  out.reserve(mask.cols);
  for (int x = 0; x < mask.cols; ++x)
    if (first[x] >= 0) out.push_back({double(x), refine(fraction, x, first[x], order)});
  return out;
}

}  // namespace

std::vector<EdgePoint> topEdge(const cv::Mat& mask, const cv::Mat& fraction) {
  return edge(mask, fraction, +1);
}

std::vector<EdgePoint> bottomEdge(const cv::Mat& mask, const cv::Mat& fraction) {
  return edge(mask, fraction, -1);
}

}  // namespace graintwin::vision
