#include "graintwin/vision/pile_image.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "input_location.h"
#include "require_scale.h"

namespace graintwin::vision {
namespace {

std::string mm(double metres) {
  std::ostringstream s;
  s.precision(3);
  s << metres / units::mm << " mm";
  return s.str();
}

double medianOf(std::vector<double> v) {
  GT_ASSERT(!v.empty());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct BaseLine {
  cv::Point2d a, b;  // px
  bool at_roi_bottom = false;
};

// The base is found at the toes: the bottom edge in the outer `toe_fraction` of the pile's width
// on each side. The toes lie in the plane of the axis, unlike the front of the pile's foot.
BaseLine findBase(const std::vector<EdgePoint>& bottom, const CameraModel& camera,
                  const cv::Rect& roi, double toe_fraction) {
  BaseLine base;
  if (camera.base_row) {
    base.a = {double(roi.x), *camera.base_row};
    base.b = {double(roi.x + roi.width - 1), *camera.base_row};
    return base;
  }
  const double u0 = bottom.front().u, u1 = bottom.back().u;
  const double band = std::max(2.0, toe_fraction * (u1 - u0));
  std::vector<double> left, right;
  double max_v = 0;
  for (const EdgePoint& p : bottom) {
    if (p.u <= u0 + band) left.push_back(p.v);
    if (p.u >= u1 - band) right.push_back(p.v);
    max_v = std::max(max_v, p.v);
  }
  base.a = {u0 + 0.5 * band, medianOf(left)};
  base.b = {u1 - 0.5 * band, medianOf(right)};
  base.at_roi_bottom = max_v >= roi.y + roi.height - 1.5;
  return base;
}

struct Frame {
  cv::Point2d origin, along, up;  // plane metres; unit vectors along the base and up from it
};

Frame baseFrame(cv::Point2d a_px, cv::Point2d b_px, const PlaneMapping& mapping) {
  const cv::Point2d a = mapping.toPlane(a_px), b = mapping.toPlane(b_px);
  cv::Point2d e = b - a;
  const double n = std::hypot(e.x, e.y);
  GT_ASSERT(n > 0);
  e /= n;
  if (e.x < 0) e = -e;
  return {a, e, {-e.y, e.x}};
}

}  // namespace

PileProfile surfaceProfile(const std::vector<EdgePoint>& top_edge, cv::Point2d base_a_px,
                           cv::Point2d base_b_px, const PlaneMapping& mapping, double grid_step) {
  GT_ASSERT(grid_step > 0 && mapping.valid());
  PileProfile out;
  if (top_edge.empty()) return out;
  const Frame f = baseFrame(base_a_px, base_b_px, mapping);
  std::vector<double> xs, hs;
  for (const EdgePoint& p : top_edge) {
    const cv::Point2d d = mapping.toPlane({p.u, p.v}) - f.origin;
    xs.push_back(d.dot(f.along));
    hs.push_back(std::max(0.0, d.dot(f.up)));
  }
  // Bin averages (x and h) on the grid, then linear interpolation at the grid nodes; three empty
  // nodes on each side mark where the material ends.
  const double x0 = std::floor(*std::min_element(xs.begin(), xs.end()) / grid_step) * grid_step;
  const double x1 = *std::max_element(xs.begin(), xs.end());
  const int bins = static_cast<int>(std::ceil((x1 - x0) / grid_step)) + 1;
  std::vector<double> sx(bins, 0), sh(bins, 0), n(bins, 0);
  for (size_t i = 0; i < xs.size(); ++i) {
    const int b = std::clamp(static_cast<int>(std::lround((xs[i] - x0) / grid_step)), 0, bins - 1);
    sx[b] += xs[i], sh[b] += hs[i], n[b] += 1;
  }
  std::vector<double> bx, bh;
  for (int b = 0; b < bins; ++b)
    if (n[b] > 0) bx.push_back(sx[b] / n[b]), bh.push_back(sh[b] / n[b]);
  const int pad = 3;
  for (int k = -pad; k < bins + pad; ++k) {
    const double x = x0 + k * grid_step;
    double h = 0;
    if (k >= 0 && k < bins && !bx.empty()) {
      const auto it = std::lower_bound(bx.begin(), bx.end(), x);
      if (it == bx.begin())
        h = bh.front();
      else if (it == bx.end())
        h = bh.back();
      else {
        const size_t j = it - bx.begin();
        const double t = (x - bx[j - 1]) / (bx[j] - bx[j - 1]);
        // A gap of more than two grid steps is a gap in the material (h = 0), not a surface.
        h = bx[j] - bx[j - 1] > 2.5 * grid_step ? 0.0 : bh[j - 1] + t * (bh[j] - bh[j - 1]);
      }
    }
    out.x.push_back(x);
    out.h.push_back(h);
  }
  return out;
}

PileImageResult measurePileImage(const cv::Mat& image, const cv::Mat& background,
                                 const CameraModel& camera, const PileImageOptions& options) {
  requireScale(camera);
  const cv::Rect roi = camera.roi.value_or(cv::Rect(0, 0, image.cols, image.rows));
  PileImageResult r;
  r.segmentation = segmentMaterial(image, background, options.segmentation, roi);
  const double area = keepLargestComponent(r.segmentation);
  if (r.segmentation.regions.empty() || area < 1)
    GT_INPUT_ERROR(InputLocation{}, "no pile found: the segmentation is empty");
  if (area > 0.9 * roi.area())
    GT_INPUT_ERROR(InputLocation{},
                   "segmentation failed: material fills " +
                       std::to_string(int(100.0 * area / roi.area())) +
                       " % of the region of interest (wrong background or threshold?)");
  r.top_edge = topEdge(r.segmentation);
  const std::vector<EdgePoint> bottom = bottomEdge(r.segmentation);
  const BaseLine base = findBase(bottom, camera, roi, options.toe_fraction);
  r.base_left_px = base.a;
  r.base_right_px = base.b;
  if (base.at_roi_bottom && !camera.base_row)
    r.warnings.push_back(
        "material reaches the bottom of the region of interest: the base may be "
        "segmented with the pile; give camera.base_row_px");
  const double tilt = std::atan2(base.b.y - base.a.y, base.b.x - base.a.x) / units::deg;
  if (std::abs(tilt) > 2.0)
    r.warnings.push_back("base line tilted by " + std::to_string(tilt) +
                         " deg in the image: camera roll or an uneven base");
  if (r.top_edge.front().u <= roi.x + 1 || r.top_edge.back().u >= roi.x + roi.width - 2)
    r.warnings.push_back(
        "pile touches the side of the image or region of interest: profile and "
        "base diameter incomplete");
  double top_v = 1e9;
  for (const EdgePoint& p : r.top_edge) top_v = std::min(top_v, p.v);
  if (top_v <= roi.y + 1) r.warnings.push_back("pile cut off at the top of the image");

  PileProfile plane = surfaceProfile(r.top_edge, base.a, base.b, camera.mapping, options.grid_step);
  r.observables = measurePile(plane, options.window);
  if (r.observables.pile_height < options.min_pile_height)
    GT_INPUT_ERROR(InputLocation{},
                   "no pile found: the tallest material is " + mm(r.observables.pile_height) +
                       " above the base (minimum " + mm(options.min_pile_height) + ")");
  r.profile = plane;
  for (double& x : r.profile.x) x -= r.observables.axis_x;
  r.observables.warnings.insert(r.observables.warnings.begin(), r.warnings.begin(),
                                r.warnings.end());
  return r;
}

}  // namespace graintwin::vision
