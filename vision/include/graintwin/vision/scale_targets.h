// The pixel-to-plane mapping measured from an object of known size in the image.
#pragma once

#include <opencv2/core.hpp>

#include "graintwin/vision/camera.h"
#include "graintwin/vision/plane_mapping.h"

namespace graintwin::vision {

// A checkerboard with `inner_corners` (per row, per column) and squares of `square_size` m lying
// in the measurement plane. Returns the homography pixel -> plane (perspective corrected; the
// origin at the first corner, Y up). Throws InputError when the board is not found.
PlaneMapping mappingFromCheckerboard(const cv::Mat& image, cv::Size inner_corners,
                                     double square_size);
// Pixels per metre from ArUco markers of side `marker_size` m (mean over all markers found).
// Throws InputError when no marker of `dictionary` is found or the name is unknown.
double scaleFromAruco(const cv::Mat& image, const std::string& dictionary, double marker_size);
// Pixels per metre from an object of known width crossing the horizontal `band` (px) of the image,
// e.g. the base pipe's outer diameter: its left and right edges at the 50 % level between the
// object and the backdrop. Throws InputError when no object with two edges is found.
double scaleFromReferenceWidth(const cv::Mat& image, cv::Rect band, double true_width);

// Fills `camera.mapping` from its scale target measured in `image` (or in the target's own
// image file). Throws InputError when the camera has neither a scale nor a target.
void resolveScale(CameraModel& camera, const cv::Mat& image);

}  // namespace graintwin::vision
