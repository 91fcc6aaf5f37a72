#include "graintwin/vision/hopper.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "graintwin/core/error.h"
#include "graintwin/vision/image_kind.h"
#include "input_location.h"
#include "require_scale.h"

namespace graintwin::vision {

HopperImageResult measureHopperImage(const cv::Mat& image, const cv::Mat& background,
                                     const CameraModel& camera, const PileImageOptions& options) {
  requireScale(camera);
  const cv::Rect roi = camera.roi.value_or(cv::Rect(0, 0, image.cols, image.rows));
  HopperImageResult r;
  r.segmentation = segmentMaterial(image, background, options.segmentation, roi);
  // The material left on the base may be two heaps (one at each wall): keep every large part.
  if (removeSmallComponents(r.segmentation, 0.05) < 1)
    GT_INPUT_ERROR(InputLocation{}, "no material found in the hopper's region of interest");
  refuseDrumPhoto(r.segmentation, image.size(), "vision hopper");
  r.top_edge = topEdge(r.segmentation);
  if (camera.base_row) {
    r.base_left_px = {double(roi.x), *camera.base_row};
    r.base_right_px = {double(roi.x + roi.width - 1), *camera.base_row};
  } else {
    // The material lies on the flat base: the base is the median bottom edge of each half.
    const std::vector<EdgePoint> bottom = bottomEdge(r.segmentation);
    const double mid = 0.5 * (bottom.front().u + bottom.back().u);
    std::vector<double> left, right;
    for (const EdgePoint& p : bottom) (p.u < mid ? left : right).push_back(p.v);
    if (left.empty() || right.empty())
      GT_INPUT_ERROR(InputLocation{},
                     "material on one side of the hopper only: give camera.base_row_px");
    auto median = [](std::vector<double> v) {
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2];
    };
    r.base_left_px = {bottom.front().u, median(left)};
    r.base_right_px = {bottom.back().u, median(right)};
  }
  r.surface = surfaceProfile(r.top_edge, r.base_left_px, r.base_right_px, camera.mapping,
                             options.grid_step);
  // Trim the zero padding: inside the hopper every column between the walls is surface.
  PileProfile trimmed;
  for (size_t i = 0; i < r.surface.size(); ++i) {
    const double x = r.surface.x[i];
    if (x < r.surface.x.front() + 3 * options.grid_step - 1e-12 ||
        x > r.surface.x.back() - 3 * options.grid_step + 1e-12)
      continue;
    trimmed.x.push_back(x);
    trimmed.h.push_back(r.surface.h[i]);
  }
  r.surface = trimmed;
  double sum = 0;
  for (double h : r.surface.h) sum += h;
  r.mean_height = r.surface.empty() ? 0 : sum / r.surface.size();
  r.drained = measureDrainedAngle(r.surface, options.window);
  return r;
}

}  // namespace graintwin::vision
