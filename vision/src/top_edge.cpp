#include "graintwin/vision/top_edge.h"

#include <algorithm>
#include <climits>

#include "graintwin/core/error.h"

namespace graintwin::vision {
namespace {

// Extreme row of each column over the contours' points: the smallest row (order +1, top) or
// the largest (order -1, bottom). Index: column - x0; INT_MIN/INT_MAX where no point.
struct Extremes {
  int x0 = 0;
  std::vector<int> rows;
};

Extremes extremeRows(const std::vector<std::vector<cv::Point>>& regions, int order) {
  Extremes e;
  int x0 = INT_MAX, x1 = INT_MIN;
  for (const auto& c : regions)
    for (const cv::Point& p : c) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
  if (x0 > x1) return e;
  e.x0 = x0;
  e.rows.assign(x1 - x0 + 1, order > 0 ? INT_MAX : INT_MIN);
  for (const auto& c : regions)
    for (const cv::Point& p : c) {
      int& r = e.rows[p.x - x0];
      r = order > 0 ? std::min(r, p.y) : std::max(r, p.y);
    }
  return e;
}

// Sub-pixel row where the fraction crosses 0.5 near `row`, approaching from outside the material
// (from above when `order` = +1). Searches a few pixels into and out of the material.
double refine(const Segmentation& s, int x, int row, int order) {
  const int limit = 4, rows = s.evidence.rows;
  auto f = [&](int y) { return s.fractionAt(std::clamp(y, 0, rows - 1), x); };
  int y = row;
  for (int k = 0; k < limit && f(y) < 0.5; ++k) y += order;
  for (int k = 0; k < limit && f(y - order) >= 0.5 && y - order >= 0 && y - order < rows; ++k)
    y -= order;
  const double inside = f(y), outside = f(y - order);
  if (inside < 0.5 || outside >= 0.5 || inside == outside) return row - 0.5 * order;
  const double t = (0.5 - outside) / (inside - outside);
  return (y - order) + order * t;
}

std::vector<EdgePoint> edge(const Segmentation& s, int order) {
  GT_ASSERT(s.evidence.type() == CV_8U);
  const Extremes e = extremeRows(s.regions, order);
  std::vector<EdgePoint> out;
  out.reserve(e.rows.size());
  for (size_t i = 0; i < e.rows.size(); ++i) {
    const int r = e.rows[i];
    if (r == INT_MAX || r == INT_MIN) continue;
    const int x = e.x0 + static_cast<int>(i);
    out.push_back({double(x), refine(s, x, r, order)});
  }
  return out;
}

}  // namespace

std::vector<EdgePoint> topEdge(const Segmentation& s) {
  return edge(s, +1);
}
std::vector<EdgePoint> bottomEdge(const Segmentation& s) {
  return edge(s, -1);
}

}  // namespace graintwin::vision
