// What a real camera adds to an ideal image: defocus/motion blur, vignetting, an illumination
// gradient across the frame and sensor noise. Applied to a linear image in the order light
// (gradient, vignetting), optics (defocus, motion blur), sensor (noise, 8-bit quantisation).
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace graintwin::vision {

struct CameraEffects {
  double blur_sigma = 0;             // px, Gaussian defocus blur (0 = none)
  double motion_blur_length = 0;     // px, linear motion blur length (0 = none)
  double motion_blur_angle = 0;      // rad, direction of the motion blur from the image x axis
  double vignetting = 0;             // -, brightness loss at the frame corners (0..1)
  double illumination_gradient = 0;  // -, brightness varies by this fraction across the frame
  double gradient_angle = 0;         // rad, direction of increasing brightness from the x axis
  double noise_sigma = 0;            // -, Gaussian noise std in units of full scale (10/255 ...)
  std::uint64_t noise_seed = 1;      // -, seed of the noise
};

// `linear` is CV_32FC3 in 0..1; returns the 8-bit BGR image with the effects applied.
cv::Mat applyCameraEffects(const cv::Mat& linear, const CameraEffects& effects);

}  // namespace graintwin::vision
