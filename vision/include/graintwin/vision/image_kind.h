// The wrong kind of image for a measurement, named as such rather than measured: a drum photo
// given to `vision profile` or `vision hopper` (docs/vision.md, "The wrong kind of image").
#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "graintwin/vision/segmentation.h"

namespace graintwin::vision {

struct CircularOutline {
  cv::Point2d centre;  // px
  double radius = 0;   // px
  double share = 0;    // -, fraction of the outline's points on the circle
  double turn = 0;     // rad, angle the points on the circle span about the centre
};

// The circle the outline of the regions of `s` follows, when it follows one over at least
// 150 deg with at least 40 % of its points within max(1.5 px, 1 % of the radius): the wall of
// a drum, or the curved bottom of a drum's charge. A pile's outline (straight flanks, a flat
// base) follows none. The radius must be at least a tenth of the image's smaller side.
std::optional<CircularOutline> circularOutline(const Segmentation& s, cv::Size image);

// Fraction of the circle (centre, radius in px) along which the image has an edge: the grey
// levels 3 px inside and outside differ by more than 15 of 255 (sampled every degree). A drum's
// wall gives one nearly all round; the strongest circle in a pile photo does not.
double circleEdgeSupport(const cv::Mat& image, cv::Point2d centre, double radius);
// A circle found with less support is no drum's wall.
inline constexpr double kMinDrumWallSupport = 0.5;

// Throws InputError naming a drum photo (circularOutline) given to `command`.
void refuseDrumPhoto(const Segmentation& s, cv::Size image, const std::string& command);

}  // namespace graintwin::vision
