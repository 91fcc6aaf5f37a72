#include "graintwin/vision/plane_mapping.h"

#include <cmath>

#include "graintwin/core/error.h"

namespace graintwin::vision {

PlaneMapping PlaneMapping::fromScale(double px_per_m, cv::Point2d origin_px) {
  GT_ASSERT(px_per_m > 0 && std::isfinite(px_per_m));
  const double s = 1.0 / px_per_m;
  return fromHomography(cv::Matx33d(s, 0, -s * origin_px.x,  //
                                    0, -s, s * origin_px.y,  //
                                    0, 0, 1));
}

PlaneMapping PlaneMapping::fromHomography(const cv::Matx33d& pixel_to_plane) {
  PlaneMapping m;
  m.to_plane_ = pixel_to_plane;
  GT_ASSERT(std::abs(cv::determinant(pixel_to_plane)) > 0);
  m.to_pixel_ = pixel_to_plane.inv();
  m.valid_ = true;
  return m;
}

namespace {
cv::Point2d apply(const cv::Matx33d& h, cv::Point2d p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}
}  // namespace

cv::Point2d PlaneMapping::toPlane(cv::Point2d pixel) const {
  return apply(to_plane_, pixel);
}
cv::Point2d PlaneMapping::toPixel(cv::Point2d plane_m) const {
  return apply(to_pixel_, plane_m);
}

double PlaneMapping::pxPerMetreAt(cv::Point2d pixel) const {
  // Jacobian of pixel -> plane by central differences over one pixel.
  const cv::Point2d dx =
      toPlane(pixel + cv::Point2d(0.5, 0)) - toPlane(pixel - cv::Point2d(0.5, 0));
  const cv::Point2d dy =
      toPlane(pixel + cv::Point2d(0, 0.5)) - toPlane(pixel - cv::Point2d(0, 0.5));
  const double area = std::abs(dx.x * dy.y - dx.y * dy.x);  // m^2 per px^2
  GT_ASSERT(area > 0);
  return 1.0 / std::sqrt(area);
}

}  // namespace graintwin::vision
