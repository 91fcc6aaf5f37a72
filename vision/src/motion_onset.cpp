#include "graintwin/vision/motion_onset.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"

namespace graintwin::vision {

MotionOnsetDetector::MotionOnsetDetector(MotionOnsetOptions options, cv::Rect roi)
    : options_(options), roi_(roi) {
  GT_ASSERT(options_.still_frames >= 2 && options_.persistence >= 1);
}

// 8-bit grey, smoothed: the per-frame cost is a few passes over the frame (no float images).
cv::Mat MotionOnsetDetector::prepare(const cv::Mat& frame) const {
  cv::Mat part = roi_.area() > 0 ? frame(roi_ & cv::Rect(0, 0, frame.cols, frame.rows)) : frame;
  cv::Mat grey = part;
  if (part.channels() == 3) cv::cvtColor(part, grey, cv::COLOR_BGR2GRAY);
  if (options_.blur_sigma > 0) {
    const int k = std::max(3, 2 * static_cast<int>(std::ceil(2.5 * options_.blur_sigma)) + 1);
    cv::Mat out;
    cv::GaussianBlur(grey, out, cv::Size(k, k), options_.blur_sigma, options_.blur_sigma);
    return out;
  }
  return grey.clone();
}

double MotionOnsetDetector::changedFractionOf(const cv::Mat& grey) const {
  cv::Mat diff, changed;
  cv::absdiff(grey, reference_, diff);
  // Changed: |frame - reference| > pixel_sigmas x noise (at least one grey level).
  const double t = std::max(1.0, std::floor(options_.pixel_sigmas * noise_sigma_));
  cv::threshold(diff, changed, t, 1, cv::THRESH_BINARY);
  return static_cast<double>(cv::countNonZero(changed)) / changed.total();
}

void MotionOnsetDetector::add(const cv::Mat& frame) {
  if (frame.empty()) GT_INPUT_ERROR(InputLocation{}, "empty frame in the recording");
  cv::Mat grey = prepare(frame);
  if (reference_.empty()) {
    reference_ = grey;
    still_.push_back(grey);
    return;
  }
  if (grey.size() != reference_.size())
    GT_INPUT_ERROR(InputLocation{}, "frame " + std::to_string(changed_.size() + still_.size()) +
                                        " differs in size from the first frame");
  if (noise_sigma_ < 0) {
    still_.push_back(grey);
    if (static_cast<int>(still_.size()) < options_.still_frames) return;
    // Noise of a difference of two still frames, robustly (median absolute deviation).
    std::vector<float> samples;
    for (size_t k = 1; k < still_.size(); ++k) {
      cv::Mat d;
      cv::subtract(still_[k], reference_, d, cv::noArray(), CV_16S);
      const int step = std::max(1, static_cast<int>(d.total() / 20000));
      const short* p = d.ptr<short>();
      for (size_t i = 0; i < d.total(); i += step) samples.push_back(std::abs(float(p[i])));
    }
    std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
    // Grey levels are integers: the median of |d| is coarse, so half a level is added.
    noise_sigma_ = std::max(0.25, 1.4826 * (samples[samples.size() / 2] + 0.5));
    for (const cv::Mat& s : still_) changed_.push_back(changedFractionOf(s));
    still_.clear();
    return;
  }
  changed_.push_back(changedFractionOf(grey));
}

int MotionOnsetDetector::onsetFrame() const {
  const int still = options_.still_frames;
  if (static_cast<int>(changed_.size()) <= still) return -1;
  double baseline = 0;
  for (int i = 0; i < still; ++i) baseline = std::max(baseline, changed_[i]);
  const double threshold = baseline + options_.min_changed_fraction;
  for (size_t i = still; i < changed_.size(); ++i) {
    bool lasting = true;
    for (int k = 0; k < options_.persistence && lasting; ++k)
      lasting = i + k < changed_.size() && changed_[i + k] > threshold;
    if (lasting) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace graintwin::vision
