// From (undistorted) image pixels to metric coordinates in the measurement plane: the vertical
// plane through the pile or drum axis, X to the right, Y up, in metres.
#pragma once

#include <opencv2/core.hpp>

namespace graintwin::vision {

class PlaneMapping {
 public:
  PlaneMapping() = default;
  // A fronto-parallel camera: `px_per_m` pixels per metre in the plane (> 0); the pixel
  // `origin_px` maps to (0, 0). Y points up (image rows grow downwards).
  static PlaneMapping fromScale(double px_per_m, cv::Point2d origin_px = {0, 0});
  // A perspective side view: `pixel_to_plane` maps homogeneous pixels to plane metres (Y up),
  // e.g. fitted to a checkerboard lying in the measurement plane.
  static PlaneMapping fromHomography(const cv::Matx33d& pixel_to_plane);

  cv::Point2d toPlane(cv::Point2d pixel) const;    // pixel -> m
  cv::Point2d toPixel(cv::Point2d plane_m) const;  // m -> pixel
  // Local scale at `pixel` in pixels per metre (geometric mean of the two axes).
  double pxPerMetreAt(cv::Point2d pixel) const;
  const cv::Matx33d& pixelToPlane() const { return to_plane_; }
  bool valid() const { return valid_; }

 private:
  cv::Matx33d to_plane_ = cv::Matx33d::eye();  // homography, pixel -> m
  cv::Matx33d to_pixel_ = cv::Matx33d::eye();  // its inverse
  bool valid_ = false;                         // a scale has been set
};

}  // namespace graintwin::vision
