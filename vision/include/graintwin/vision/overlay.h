// The image with the mask outline, the profile and the fitted lines drawn on it, for a person to
// check the measurement and for reports.
#pragma once

#include <opencv2/core.hpp>

#include "graintwin/vision/drum.h"
#include "graintwin/vision/hopper.h"
#include "graintwin/vision/pile_image.h"

namespace graintwin::vision {

cv::Mat drawPileOverlay(const cv::Mat& image, const PileImageResult& result,
                        const PlaneMapping& mapping);
cv::Mat drawDrumOverlay(const cv::Mat& image, const DrumResult& result, double px_per_m);
cv::Mat drawHopperOverlay(const cv::Mat& image, const HopperImageResult& result,
                          const PlaneMapping& mapping);

}  // namespace graintwin::vision
