#include "graintwin/vision/render_effects.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"

namespace graintwin::vision {
namespace {

// Brightness factor per pixel: a linear ramp from 1 - gradient (dark side) to 1 across the frame
// along `angle`, times 1 - vignetting (r / r_corner)^2.
cv::Mat lightingFactor(cv::Size size, const CameraEffects& e) {
  cv::Mat f(size, CV_32F);
  const double c = std::cos(e.gradient_angle), s = std::sin(e.gradient_angle);
  // Range of the projection of the four corners on the gradient direction.
  double lo = 1e300, hi = -1e300;
  for (double x : {0.0, size.width - 1.0})
    for (double y : {0.0, size.height - 1.0})
      lo = std::min(lo, x * c + y * s), hi = std::max(hi, x * c + y * s);
  const double span = std::max(hi - lo, 1e-9);
  const double cx = 0.5 * (size.width - 1), cy = 0.5 * (size.height - 1);
  const double r2_corner = cx * cx + cy * cy;
  for (int y = 0; y < size.height; ++y) {
    float* row = f.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      const double t = (x * c + y * s - lo) / span;  // 0 dark side .. 1 bright side
      const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / std::max(r2_corner, 1e-9);
      row[x] = static_cast<float>((1.0 - e.illumination_gradient * (1.0 - t)) *
                                  (1.0 - e.vignetting * r2));
    }
  }
  return f;
}

cv::Mat motionKernel(double length, double angle) {
  const int size = static_cast<int>(std::ceil(length)) | 1;
  cv::Mat k = cv::Mat::zeros(size, size, CV_32F);
  const double c = 0.5 * (size - 1);
  const int samples = std::max(2, static_cast<int>(std::ceil(length * 8)));
  for (int i = 0; i < samples; ++i) {
    const double t = (i + 0.5) / samples - 0.5;
    const double x = c + t * length * std::cos(angle), y = c + t * length * std::sin(angle);
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    auto add = [&](int xx, int yy, double w) {
      if (xx >= 0 && yy >= 0 && xx < size && yy < size)
        k.at<float>(yy, xx) += static_cast<float>(w);
    };
    add(x0, y0, (1 - fx) * (1 - fy));
    add(x0 + 1, y0, fx * (1 - fy));
    add(x0, y0 + 1, (1 - fx) * fy);
    add(x0 + 1, y0 + 1, fx * fy);
  }
  return k / cv::sum(k)[0];
}

}  // namespace

cv::Mat applyCameraEffects(const cv::Mat& linear, const CameraEffects& e) {
  GT_ASSERT(linear.type() == CV_32FC3);
  cv::Mat img = linear.clone();
  if (e.illumination_gradient > 0 || e.vignetting > 0) {
    cv::Mat f = lightingFactor(img.size(), e), f3;
    cv::merge(std::vector<cv::Mat>{f, f, f}, f3);
    cv::multiply(img, f3, img);
  }
  if (e.blur_sigma > 0)
    cv::GaussianBlur(img, img, cv::Size(0, 0), e.blur_sigma, e.blur_sigma, cv::BORDER_REPLICATE);
  if (e.motion_blur_length > 1)
    cv::filter2D(img, img, -1, motionKernel(e.motion_blur_length, e.motion_blur_angle), {-1, -1}, 0,
                 cv::BORDER_REPLICATE);
  if (e.noise_sigma > 0) {
    cv::Mat noise(img.size(), CV_32FC3);
    cv::RNG rng(e.noise_seed);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(e.noise_sigma));
    img += noise;
  }
  cv::Mat out;
  img.convertTo(out, CV_8UC3, 255.0);  // rounds and saturates to 0..255
  return out;
}

}  // namespace graintwin::vision
