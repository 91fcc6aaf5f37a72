#include "graintwin/twin/drum_view.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"

namespace graintwin::twin {

namespace {

constexpr int kShift = 4;  // sub-pixel bits of the drawn circles
constexpr double kSub = 1 << kShift;

// Sets the pixels whose centres lie inside the disk (u, v, r in px) to 1. OpenCV's filled
// circle covers about half a pixel more all round (347 pixels for r = 10 px, pi r^2 = 314);
// the average over the samples smooths the edges.
void fillDisk(cv::Mat& cover, double u, double v, double r) {
  const int v0 = std::max(0, static_cast<int>(std::ceil(v - r)));
  const int v1 = std::min(cover.rows - 1, static_cast<int>(std::floor(v + r)));
  for (int y = v0; y <= v1; ++y) {
    const double half = std::sqrt(std::max(0.0, r * r - (y - v) * (y - v)));
    const int u0 = std::max(0, static_cast<int>(std::ceil(u - half)));
    const int u1 = std::min(cover.cols - 1, static_cast<int>(std::floor(u + half)));
    if (u1 >= u0) std::fill(cover.ptr<uchar>(y) + u0, cover.ptr<uchar>(y) + u1 + 1, uchar(1));
  }
}

}  // namespace

DrumViewAverage::DrumViewAverage(const DrumView& view) : view_(view) {
  GT_ASSERT(view.size.width > 0 && view.size.height > 0 && view.px_per_m > 0);
  sum_ = cv::Mat::zeros(view.size, CV_32F);
}

void DrumViewAverage::add(const sim::rigs::SphereSet& s) {
  cv::Mat cover = cv::Mat::zeros(view_.size, CV_8U);
  const double sign = view_.mirrored ? -1 : 1;
  for (size_t i = 0; i < s.centre.size(); ++i) {
    const double u = view_.centre.x + sign * s.centre[i].x * view_.px_per_m;
    const double v = view_.centre.y - s.centre[i].z * view_.px_per_m;
    const double r = s.radius[i] * view_.px_per_m;
    fillDisk(cover, u, v, r);
  }
  cv::Mat f;
  cover.convertTo(f, CV_32F);
  sum_ += f;
  ++samples_;
}

void DrumViewAverage::merge(const DrumViewAverage& other) {
  GT_ASSERT(other.sum_.size() == sum_.size());
  sum_ += other.sum_;
  samples_ += other.samples_;
}

cv::Mat DrumViewAverage::image() const {
  cv::Mat grey(view_.size, CV_8U, cv::Scalar(255));
  const double n = std::max(samples_, 1);
  for (int v = 0; v < grey.rows; ++v)
    for (int u = 0; u < grey.cols; ++u) {
      if (std::hypot(u - view_.centre.x, v - view_.centre.y) > view_.radius_px) continue;
      const double c = sum_.at<float>(v, u) / n;
      grey.at<uchar>(v, u) = cv::saturate_cast<uchar>(
          view_.empty_level + c * (view_.material_level - view_.empty_level));
    }
  cv::circle(grey, cv::Point(cvRound(view_.centre.x * kSub), cvRound(view_.centre.y * kSub)),
             cvRound(view_.radius_px * kSub), 90, 1, cv::LINE_AA, kShift);
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

}  // namespace graintwin::twin
