// Flat-bottomed hopper: the drained angle of the material left on the base, and the free surface
// inside the hopper (per frame of a video).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/core/drained_angle.h"
#include "graintwin/core/pile_profile.h"
#include "graintwin/vision/camera.h"
#include "graintwin/vision/pile_image.h"

namespace graintwin::vision {

// DrainedAngle and measureDrainedAngle (the crater fit): core/drained_angle.h.

struct HopperImageResult {
  PileProfile surface;              // m, material height above the base against x (plane frame)
  DrainedAngle drained;             // the crater fit of `surface`
  double mean_height = 0;           // m, mean surface height over the region of interest
  Segmentation segmentation;        // mask and material fraction
  std::vector<EdgePoint> top_edge;  // px, sub-pixel top of the material
  cv::Point2d base_left_px, base_right_px;  // px, the base line
};

// The material surface inside `camera.roi` (the hopper's interior). The base row comes from the
// camera (base_row) or, when absent, from the bottom edge of the material. Throws InputError
// when no material is found.
HopperImageResult measureHopperImage(const cv::Mat& image, const cv::Mat& background,
                                     const CameraModel& camera, const PileImageOptions& options);

}  // namespace graintwin::vision
