#include "graintwin/vision/pile_image.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "graintwin/vision/base_detection.h"
#include "graintwin/vision/image_kind.h"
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

// The base given (camera.base_row_px, --base-row) as a level line across the region.
BaseEstimate givenBase(double row, const cv::Rect& roi) {
  BaseEstimate b;
  b.method = BaseMethod::given;
  b.confidence = 1;
  b.left_px = {double(roi.x), row};
  b.right_px = {double(roi.x + roi.width - 1), row};
  return b;
}

std::string pxText(double px) {
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << px << " px";
  return s.str();
}

// The base from the camera when given, checked against the image (a warning when the image's
// own base, found with confidence, lies elsewhere); else found in the image, or refused.
BaseEstimate pileBase(const PileImageResult& r, const std::vector<EdgePoint>& bottom,
                      const CameraModel& camera, const cv::Rect& roi,
                      const PileImageOptions& options) {
  BaseDetectionOptions o;
  o.toe_fraction = options.toe_fraction;
  if (!camera.base_row) {
    const BaseEstimate found = detectBase(r.segmentation, r.top_edge, bottom, roi, o);
    if (found.confidence < o.min_confidence)
      GT_INPUT_ERROR(InputLocation{},
                     "the base the pile stands on was not found with confidence (" + found.doubt +
                         "): no angle is measured; give --base-row PX (camera.base_row_px in a "
                         "manifest), the image row of the base's top edge under the pile, and "
                         "--roi around the pile if the scene is busy");
    return found;
  }
  BaseEstimate given = givenBase(*camera.base_row, roi);
  try {
    const BaseEstimate found = detectBase(r.segmentation, r.top_edge, bottom, roi, o);
    double apex = 1e9, apex_u = 0;
    for (const EdgePoint& p : r.top_edge)
      if (p.v < apex) apex = p.v, apex_u = p.u;
    const double seen = found.rowAt(apex_u), height_px = std::max(1.0, seen - apex);
    if (found.confidence < o.min_confidence ||
        std::abs(seen - *camera.base_row) <= std::max(2.0, 0.03 * height_px))
      return given;
    // The image's own base lies elsewhere: warn (the row given is still what is measured from).
    given.notes.push_back("the image's base (row " + pxText(seen) + " under the apex, found by " +
                          baseMethodName(found.method) + ") disagrees with the base row given (" +
                          pxText(*camera.base_row) + "): check camera.base_row_px / --base-row");
  } catch (const InputError&) {
    // No base of its own in view (no flank, cut by the frame): nothing to check against.
  }
  return given;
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
  refuseDrumPhoto(r.segmentation, image.size(), "vision profile");
  r.base = pileBase(r, bottomEdge(r.segmentation), camera, roi, options);
  r.base_left_px = r.base.left_px;
  r.base_right_px = r.base.right_px;
  r.top_edge = pileColumns(r.top_edge, r.base, roi);
  r.warnings.insert(r.warnings.end(), r.base.notes.begin(), r.base.notes.end());
  if (r.top_edge.size() < 3) GT_INPUT_ERROR(InputLocation{}, "no pile found above the base");
  const double tilt =
      std::atan2(r.base.right_px.y - r.base.left_px.y, r.base.right_px.x - r.base.left_px.x) /
      units::deg;
  if (std::abs(tilt) > 2.0)
    r.warnings.push_back("base line tilted by " + std::to_string(tilt) +
                         " deg in the image: camera roll or an uneven base");
  const bool touches =
      r.top_edge.front().u <= roi.x + 1 || r.top_edge.back().u >= roi.x + roi.width - 2;
  if (touches && camera.base_row)  // the base given: measured as before, with a warning
    r.warnings.push_back(
        "pile touches the side of the image or region of interest: profile and "
        "base diameter incomplete");
  else if (touches)
    GT_INPUT_ERROR(InputLocation{},
                   std::string("the pile is cut by the ") +
                       (r.top_edge.front().u <= roi.x + 1 ? "left" : "right") +
                       " side of the frame: its foot is out of view, so its height, base and "
                       "angles would be wrong; photograph the whole pile (or widen --roi)");
  double top_v = 1e9;
  for (const EdgePoint& p : r.top_edge) top_v = std::min(top_v, p.v);
  if (top_v <= roi.y + 1)
    GT_INPUT_ERROR(InputLocation{},
                   "the pile is cut by the top of the frame: its height and angles would be "
                   "wrong; photograph the whole pile (or widen --roi)");

  PileProfile plane = surfaceProfile(r.top_edge, r.base.left_px, r.base.right_px, camera.mapping,
                                     options.grid_step);
  r.observables = measurePile(plane, options.window);
  if (r.observables.pile_height < options.min_pile_height)
    GT_INPUT_ERROR(InputLocation{},
                   "no pile found: the tallest material is " + mm(r.observables.pile_height) +
                       " above the base (minimum " + mm(options.min_pile_height) + ")");
  r.profile = plane;
  for (double& x : r.profile.x) x -= r.observables.axis_x;
  const Frame f = baseFrame(r.base.left_px, r.base.right_px, camera.mapping);
  r.axis_base_px = camera.mapping.toPixel(f.origin + f.along * r.observables.axis_x);
  r.observables.warnings.insert(r.observables.warnings.begin(), r.warnings.begin(),
                                r.warnings.end());
  return r;
}

}  // namespace graintwin::vision
