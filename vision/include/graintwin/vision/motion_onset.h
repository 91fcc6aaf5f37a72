// The release or gate-opening frame of a recording, found from the onset of motion.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace graintwin::vision {

struct MotionOnsetOptions {
  int still_frames = 3;       // -, frames at the start assumed still (noise reference), >= 2
  double pixel_sigmas = 5.0;  // -, a pixel changed when |frame - reference| > this x noise
  double min_changed_fraction = 2e-4;  // -, of the region, on top of the still frames' level
  int persistence = 2;                 // -, frames the change must last to count as onset
  double blur_sigma = 1.0;             // px, smoothing before differencing
};

// Accumulates frames one by one (call add() for each) and finds the first frame whose change
// against the reference (the first frame) stands out of the noise of the still frames.
class MotionOnsetDetector {
 public:
  explicit MotionOnsetDetector(MotionOnsetOptions options = {}, cv::Rect roi = {});
  void add(const cv::Mat& frame);
  // Fraction of changed pixels of each frame added so far.
  const std::vector<double>& changedFraction() const { return changed_; }
  // Index (0-based) of the onset frame, or -1 when no motion was found.
  int onsetFrame() const;
  double noiseSigma() const { return noise_sigma_; }  // grey levels (0-255) per pixel

 private:
  MotionOnsetOptions options_;
  cv::Rect roi_;
  cv::Mat reference_;           // CV_32F, first frame (smoothed)
  std::vector<cv::Mat> still_;  // frames kept until the noise is known
  double noise_sigma_ = -1;
  std::vector<double> changed_;
  double changedFractionOf(const cv::Mat& grey) const;
  cv::Mat prepare(const cv::Mat& frame) const;
};

}  // namespace graintwin::vision
