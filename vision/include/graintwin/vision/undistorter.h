// Lens-distortion correction with the remap tables computed once per frame size.
#pragma once

#include <opencv2/core.hpp>

#include "graintwin/vision/camera.h"

namespace graintwin::vision {

class Undistorter {
 public:
  explicit Undistorter(Intrinsics intrinsics);
  // The frame as an ideal pinhole camera with the same camera matrix would see it.
  cv::Mat apply(const cv::Mat& frame);

 private:
  Intrinsics intrinsics_;
  cv::Size size_;
  cv::Mat map1_, map2_;
};

// Undistorts when `camera` has intrinsics, else returns `frame` unchanged (shared data).
cv::Mat undistortIfNeeded(const CameraModel& camera, const cv::Mat& frame);

}  // namespace graintwin::vision
