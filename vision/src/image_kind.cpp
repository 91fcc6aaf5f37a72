#include "graintwin/vision/image_kind.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"
#include "input_location.h"

namespace graintwin::vision {
namespace {

struct Circle {
  cv::Point2d c;
  double r = 0;
};

// The circle through three points; radius 0 when they are (nearly) on a line.
Circle throughThree(cv::Point2d a, cv::Point2d b, cv::Point2d c) {
  const double d = 2 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
  if (std::abs(d) < 1e-6) return {};
  const double a2 = a.dot(a), b2 = b.dot(b), c2 = c.dot(c);
  const cv::Point2d o((a2 * (b.y - c.y) + b2 * (c.y - a.y) + c2 * (a.y - b.y)) / d,
                      (a2 * (c.x - b.x) + b2 * (a.x - c.x) + c2 * (b.x - a.x)) / d);
  return {o, std::hypot(a.x - o.x, a.y - o.y)};
}

CircularOutline support(const std::vector<cv::Point2d>& pts, const Circle& k) {
  const double tol = std::max(1.5, 0.01 * k.r);
  constexpr int kBins = 36;
  bool bin[kBins] = {};
  int on = 0;
  for (const auto& p : pts) {
    if (std::abs(std::hypot(p.x - k.c.x, p.y - k.c.y) - k.r) > tol) continue;
    ++on;
    const double a = std::atan2(p.y - k.c.y, p.x - k.c.x) + std::numbers::pi;
    bin[std::min(kBins - 1, static_cast<int>(a / (2 * std::numbers::pi) * kBins))] = true;
  }
  CircularOutline o{k.c, k.r, pts.empty() ? 0.0 : double(on) / pts.size(), 0};
  o.turn = std::count(bin, bin + kBins, true) * 2 * std::numbers::pi / kBins;
  return o;
}

}  // namespace

std::optional<CircularOutline> circularOutline(const Segmentation& s, cv::Size image) {
  size_t total = 0;
  for (const auto& c : s.regions) total += c.size();
  const size_t every = std::max<size_t>(1, total / 600);  // enough points, bounded cost
  std::vector<cv::Point2d> pts;
  size_t k = 0;
  for (const auto& c : s.regions)
    for (const cv::Point& p : c)
      if (k++ % every == 0) pts.push_back(p);
  const int n = static_cast<int>(pts.size());
  if (n < 30) return std::nullopt;
  const double min_radius = 0.1 * std::min(image.width, image.height);
  CircularOutline best;
  // Triples spread along the outline from every part of it (a fixed pattern: the result is
  // reproducible).
  const int step = std::max(1, n / 60);
  for (int i = 0; i < n; i += step)
    for (const int spread : {n / 3, n / 5, n / 8}) {
      const Circle k = throughThree(pts[i], pts[(i + spread) % n], pts[(i + 2 * spread) % n]);
      if (k.r < min_radius || k.r > 2 * std::max(image.width, image.height)) continue;
      const CircularOutline o = support(pts, k);
      if (o.share > best.share) best = o;
    }
  if (best.share >= 0.4 && best.turn >= 150 * std::numbers::pi / 180) return best;
  return std::nullopt;
}

double circleEdgeSupport(const cv::Mat& image, cv::Point2d centre, double radius) {
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  cv::GaussianBlur(grey, grey, cv::Size(5, 5), 1.0);
  auto at = [&](double u, double v) {
    const int x = std::clamp(static_cast<int>(std::lround(u)), 0, grey.cols - 1);
    const int y = std::clamp(static_cast<int>(std::lround(v)), 0, grey.rows - 1);
    return double(grey.at<uchar>(y, x));
  };
  int edge = 0;
  for (int deg = 0; deg < 360; ++deg) {
    const double a = deg * std::numbers::pi / 180, cu = std::cos(a), cv_ = std::sin(a);
    const double in = at(centre.x + (radius - 3) * cu, centre.y + (radius - 3) * cv_);
    const double out = at(centre.x + (radius + 3) * cu, centre.y + (radius + 3) * cv_);
    edge += std::abs(in - out) > 15;
  }
  return edge / 360.0;
}

void refuseDrumPhoto(const Segmentation& s, cv::Size image, const std::string& command) {
  const std::optional<CircularOutline> c = circularOutline(s, image);
  if (!c) return;
  char where[96];
  std::snprintf(where, sizeof where, "a circle of radius %.0f px about (%.0f, %.0f) px", c->radius,
                c->centre.x, c->centre.y);
  GT_INPUT_ERROR(InputLocation{}, "this looks like a drum photo, not what `graintwin " + command +
                                      "` measures: the material's outline follows " + where +
                                      " over " +
                                      std::to_string(int(c->turn * 180 / 3.14159265 + 0.5)) +
                                      " deg; use `graintwin vision drum`");
}

}  // namespace graintwin::vision
