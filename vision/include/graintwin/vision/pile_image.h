// Pile observables from a side-view image: segment, take the top edge, map to the measurement
// plane, measure with core's measurePile (the same flank fit as the simulation).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/core/pile_profile.h"
#include "graintwin/vision/base_detection.h"
#include "graintwin/vision/camera.h"
#include "graintwin/vision/segmentation.h"
#include "graintwin/vision/top_edge.h"

namespace graintwin::vision {

struct PileImageOptions {
  SegmentationOptions segmentation;  // how material is told from background
  FlankWindow window;                // fit window, fractions of the pile height (observables.md)
  double grid_step = 1e-3;           // m, spacing of the output profile (observables.md: 1 mm)
  double min_pile_height = 3e-3;     // m, a smaller region is "no pile found"
  double toe_fraction = 0.12;        // -, outer fraction of the pile width where the base is found
};

struct PileImageResult {
  PileProfile profile;                      // m, centred on the pile axis, uniform grid
  PileObservables observables;              // SI; axis_x in the plane's frame before centring
  Segmentation segmentation;                // mask and material fraction (full image size)
  std::vector<EdgePoint> top_edge;          // px, sub-pixel top edge of the pile
  cv::Point2d base_left_px, base_right_px;  // px, two points of the base line
  BaseEstimate base;                        // the base line, how it was found, confidence
  cv::Point2d axis_base_px;                 // px, where the pile axis meets the base line
  std::vector<std::string> warnings;        // image-level warnings (also in observables.warnings)
};

// Measures the pile in `image` (undistorted already). `background` may be empty unless the
// segmentation method needs it. The base is camera.base_row when given (checked against the
// image: a warning when they disagree), else found (base_detection.h). Throws InputError when no
// pile is found, no scale is known, the base is not found with confidence, or the image is of
// the wrong kind (a drum, an empty rig, a pile cut by the frame).
PileImageResult measurePileImage(const cv::Mat& image, const cv::Mat& background,
                                 const CameraModel& camera, const PileImageOptions& options);

// Height profile of the material's free surface against the base line, for hoppers and other
// non-pile surfaces: the same steps as measurePileImage without the pile fit. Not centred.
PileProfile surfaceProfile(const std::vector<EdgePoint>& top_edge, cv::Point2d base_a_px,
                           cv::Point2d base_b_px, const PlaneMapping& mapping, double grid_step);

}  // namespace graintwin::vision
