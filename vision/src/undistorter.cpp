#include "graintwin/vision/undistorter.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace graintwin::vision {

Undistorter::Undistorter(Intrinsics intrinsics) : intrinsics_(std::move(intrinsics)) {}

cv::Mat Undistorter::apply(const cv::Mat& frame) {
  if (frame.size() != size_) {
    size_ = frame.size();
    cv::initUndistortRectifyMap(intrinsics_.camera_matrix, intrinsics_.distortion, cv::noArray(),
                                intrinsics_.camera_matrix, size_, CV_16SC2, map1_, map2_);
  }
  cv::Mat out;
  cv::remap(frame, out, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

cv::Mat undistortIfNeeded(const CameraModel& camera, const cv::Mat& frame) {
  if (!camera.intrinsics || camera.intrinsics->distortion.empty()) return frame;
  cv::Mat out;
  cv::undistort(frame, out, camera.intrinsics->camera_matrix, camera.intrinsics->distortion);
  return out;
}

}  // namespace graintwin::vision
