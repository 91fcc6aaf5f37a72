#include "graintwin/vision/drum.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "input_location.h"

namespace graintwin::vision {
namespace {

cv::Mat greyFloat(const cv::Mat& image) {
  cv::Mat g = image;
  if (image.channels() == 3) cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
  cv::Mat f;
  g.convertTo(f, CV_32F);
  return f;
}

double median(std::vector<float>& v) {
  GT_ASSERT(!v.empty());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The two grey levels inside the disk (Otsu split of the pixels within `radius` of the centre).
void phaseLevels(const cv::Mat& grey, cv::Point2d c, double radius, bool material_darker,
                 double& empty, double& material) {
  cv::Mat disk = cv::Mat::zeros(grey.size(), CV_8U);
  cv::circle(disk, cv::Point(cvRound(c.x), cvRound(c.y)), static_cast<int>(radius), 255, -1);
  cv::Mat g8;
  grey.convertTo(g8, CV_8U);
  std::vector<uchar> inside;
  for (int y = 0; y < g8.rows; ++y)
    for (int x = 0; x < g8.cols; ++x)
      if (disk.at<uchar>(y, x)) inside.push_back(g8.at<uchar>(y, x));
  if (inside.size() < 100)
    GT_INPUT_ERROR(InputLocation{}, "drum circle is too small or outside the image");
  cv::Mat samples(1, static_cast<int>(inside.size()), CV_8U, inside.data()), split;
  const double t = cv::threshold(samples, split, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  std::vector<float> lo, hi;
  for (uchar v : inside) (v > t ? hi : lo).push_back(v);
  if (lo.empty() || hi.empty())
    GT_INPUT_ERROR(InputLocation{}, "no material/empty contrast in the drum");
  const double dark = median(lo), bright = median(hi);
  empty = material_darker ? bright : dark;
  material = material_darker ? dark : bright;
}

}  // namespace

DrumCircle findDrumCircle(const cv::Mat& image, double min_radius, double max_radius) {
  GT_ASSERT(min_radius > 0 && max_radius >= min_radius);
  cv::Mat g = image;
  if (image.channels() == 3) cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
  cv::Mat blurred;
  cv::GaussianBlur(g, blurred, cv::Size(0, 0), 2.0);
  std::vector<cv::Vec3f> circles;
  const double min_dist = std::max(image.cols, image.rows);
  cv::HoughCircles(blurred, circles, cv::HOUGH_GRADIENT_ALT, 1.5, min_dist, 300, 0.85,
                   static_cast<int>(min_radius), static_cast<int>(std::ceil(max_radius)));
  if (circles.empty())
    cv::HoughCircles(blurred, circles, cv::HOUGH_GRADIENT, 1, min_dist, 100, 40,
                     static_cast<int>(min_radius), static_cast<int>(std::ceil(max_radius)));
  if (circles.empty())
    GT_INPUT_ERROR(atKey("--drum-radius"), "no drum circle with a radius between " +
                                               std::to_string(int(min_radius)) + " and " +
                                               std::to_string(int(max_radius)) + " px found");
  return {{circles[0][0], circles[0][1]}, circles[0][2]};
}

DrumResult measureDrum(const cv::Mat& image, const DrumCircle& circle, double px_per_m,
                       const DrumOptions& o) {
  GT_ASSERT(px_per_m > 0);
  if (image.empty()) GT_INPUT_ERROR(InputLocation{}, "empty image");
  DrumResult r;
  r.circle = circle;
  cv::Mat grey = greyFloat(image);
  if (o.smooth_sigma > 0) {
    const int k = 2 * static_cast<int>(std::ceil(3 * o.smooth_sigma)) + 1;
    cv::GaussianBlur(grey, grey, cv::Size(1, k), 0, o.smooth_sigma, cv::BORDER_REPLICATE);
  }
  const double radius = circle.radius * (1 - o.inner_margin);
  phaseLevels(grey, circle.centre, radius, o.material_darker, r.empty_level, r.material_level);
  if (std::abs(r.empty_level - r.material_level) < 12)
    GT_INPUT_ERROR(InputLocation{},
                   "no material found in the drum: grey levels of the two phases "
                   "differ by less than 12");
  const double level = 0.5 * (r.empty_level + r.material_level);
  const double sign = r.material_level < r.empty_level ? 1 : -1;  // material side: sign*(L-v) > 0
  auto material = [&](double v) { return sign * (level - v) > 0; };
  const int persist = 3;
  for (int u = static_cast<int>(std::ceil(circle.centre.x - radius));
       u <= static_cast<int>(std::floor(circle.centre.x + radius)); ++u) {
    if (u < 0 || u >= grey.cols) continue;
    const double dx = u - circle.centre.x;
    const double half = std::sqrt(std::max(0.0, radius * radius - dx * dx));
    const int v0 = std::max(0, static_cast<int>(std::ceil(circle.centre.y - half)));
    const int v1 = std::min(grey.rows - 1, static_cast<int>(std::floor(circle.centre.y + half)));
    if (v1 - v0 < 2 * persist) continue;
    if (material(grey.at<float>(v0, u))) continue;  // column full of material: no surface here
    for (int v = v0 + 1; v + persist <= v1; ++v) {
      bool run = true;
      for (int k = 0; k < persist && run; ++k) run = material(grey.at<float>(v + k, u));
      if (!run) continue;
      const double a = grey.at<float>(v - 1, u), b = grey.at<float>(v, u);
      const double t = a == b ? 0.5 : (level - a) / (b - a);
      r.surface_px.push_back({double(u), v - 1 + std::clamp(t, 0.0, 1.0)});
      break;
    }
  }
  if (r.surface_px.size() < 10)
    GT_INPUT_ERROR(InputLocation{}, "no free surface found in the drum (" +
                                        std::to_string(r.surface_px.size()) + " columns)");
  for (const cv::Point2d& p : r.surface_px) {
    r.surface_x.push_back((p.x - circle.centre.x) / px_per_m);
    r.surface_h.push_back((circle.centre.y - p.y) / px_per_m);
  }
  // Middle part of the chord between the surface's two ends.
  const double xa = r.surface_x.front(), xb = r.surface_x.back();
  const double lo = xa + 0.5 * (1 - o.chord_fraction) * (xb - xa);
  const double hi = xb - 0.5 * (1 - o.chord_fraction) * (xb - xa);
  std::vector<double> fx, fh;
  for (size_t i = 0; i < r.surface_x.size(); ++i)
    if (r.surface_x[i] >= lo && r.surface_x[i] <= hi)
      fx.push_back(r.surface_x[i]), fh.push_back(r.surface_h[i]);
  r.fit = fitLine(fx, fh);
  if (!r.fit.valid) GT_INPUT_ERROR(InputLocation{}, "free surface too short for a line fit");
  r.fit_x_min = lo;
  r.fit_x_max = hi;
  r.dynamic_angle = std::abs(r.fit.angle);
  r.dynamic_angle_stderr = r.fit.angle_stderr;
  r.rises_to_right = r.fit.slope > 0;
  if (r.fit.points < 20)
    r.warnings.push_back("free surface: only " + std::to_string(r.fit.points) +
                         " points in the fit");
  if (r.dynamic_angle_stderr > 1.0 * units::deg)
    r.warnings.push_back("free surface: poor fit, standard error above 1 deg");
  if (xb - xa < 0.5 * radius / px_per_m)
    r.warnings.push_back(
        "free surface chord shorter than the drum radius: nearly empty or full drum");
  return r;
}

}  // namespace graintwin::vision
