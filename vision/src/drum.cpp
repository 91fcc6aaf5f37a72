#include "graintwin/vision/drum.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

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

// The grey image measureDrum works on: float, smoothed vertically by `o.smooth_sigma`.
cv::Mat smoothedGrey(const cv::Mat& image, const DrumOptions& o) {
  cv::Mat grey = greyFloat(image);
  if (o.smooth_sigma > 0) {
    const int k = 2 * static_cast<int>(std::ceil(3 * o.smooth_sigma)) + 1;
    cv::GaussianBlur(grey, grey, cv::Size(1, k), 0, o.smooth_sigma, cv::BORDER_REPLICATE);
  }
  return grey;
}

// Line fit over the surface points with x in [lo, hi] (m).
LineFit fitBetween(const DrumResult& r, double lo, double hi) {
  std::vector<double> fx, fh;
  for (size_t i = 0; i < r.surface_x.size(); ++i)
    if (r.surface_x[i] >= lo && r.surface_x[i] <= hi)
      fx.push_back(r.surface_x[i]), fh.push_back(r.surface_h[i]);
  return fitLine(fx, fh);
}

// The S-shape: the chord's outer thirds, the raised end's first.
void fitThirds(DrumResult& r) {
  const double xa = r.surface_x.front(), xb = r.surface_x.back(), third = (xb - xa) / 3;
  const LineFit left = fitBetween(r, xa, xa + third), right = fitBetween(r, xb - third, xb);
  r.fit_upper = r.rises_to_right ? right : left;
  r.fit_lower = r.rises_to_right ? left : right;
  r.angle_upper = r.fit_upper.valid ? std::abs(r.fit_upper.angle) : 0;
  r.angle_lower = r.fit_lower.valid ? std::abs(r.fit_lower.angle) : 0;
  if (!r.fit_upper.valid || !r.fit_lower.valid)
    r.warnings.push_back("free surface: too few points in a third of the chord for its angle");
}

double occupiedFraction(const cv::Mat& mask) {
  const int inside = cv::countNonZero(mask);
  const int material = cv::countNonZero(mask == 2);
  return inside > 0 ? double(material) / inside : 0;
}

// Bilinear grey level at (u, v), clamped to the image (the drum may touch its border).
double greyAt(const cv::Mat& g, double u, double v) {
  u = std::clamp(u, 0.0, g.cols - 1.0);
  v = std::clamp(v, 0.0, g.rows - 1.0);
  const int u0 = std::min(static_cast<int>(u), g.cols - 2),
            v0 = std::min(static_cast<int>(v), g.rows - 2);
  const double a = u - u0, b = v - v0;
  return (1 - a) * (1 - b) * g.at<float>(v0, u0) + a * (1 - b) * g.at<float>(v0, u0 + 1) +
         (1 - a) * b * g.at<float>(v0 + 1, u0) + a * b * g.at<float>(v0 + 1, u0 + 1);
}

// Along the ray from `c` at angle `a`, within `band` px of radius `r`: the outermost grey step
// of at least half the band's strongest (the drum's outer edge), at its local maximum. None
// when the band is flat or reaches outside the image.
std::optional<cv::Point2d> outerEdge(const cv::Mat& g, cv::Point2d c, double r, double a,
                                     double band) {
  constexpr double kStep = 0.25;  // px
  const int n = static_cast<int>(2 * band / kStep) + 1;
  const double end_u = c.x + (r + band) * std::cos(a), end_v = c.y + (r + band) * std::sin(a);
  if (end_u < 0 || end_v < 0 || end_u > g.cols - 1 || end_v > g.rows - 1)
    return std::nullopt;  // the edge may lie outside the image
  std::vector<double> grey(n), step(n, 0);
  for (int k = 0; k < n; ++k) {
    const double s = r - band + k * kStep;
    grey[k] = greyAt(g, c.x + s * std::cos(a), c.y + s * std::sin(a));
  }
  double strongest = 0;
  for (int k = 1; k + 1 < n; ++k) {
    step[k] = grey[k + 1] - grey[k - 1];
    strongest = std::max(strongest, std::abs(step[k]));
  }
  if (strongest < 4) return std::nullopt;  // grey levels per half pixel
  int k = n - 2;
  while (k > 0 && std::abs(step[k]) < 0.5 * strongest) --k;
  // Up to the peak of the same step (same sign), not into the next edge.
  while (k > 1 && step[k - 1] * step[k] > 0 && std::abs(step[k - 1]) > std::abs(step[k])) --k;
  const double s = r - band + k * kStep;
  return cv::Point2d{c.x + s * std::cos(a), c.y + s * std::sin(a)};
}

// Least-squares circle through `pts` (Kasa: u^2 + v^2 + A u + B v + C = 0); centre and radius.
std::optional<cv::Vec3d> fitCircle(const std::vector<cv::Point2d>& pts) {
  if (pts.size() < 10) return std::nullopt;
  cv::Mat A(static_cast<int>(pts.size()), 3, CV_64F), y(A.rows, 1, CV_64F), p;
  for (int i = 0; i < A.rows; ++i) {
    A.at<double>(i, 0) = pts[i].x;
    A.at<double>(i, 1) = pts[i].y;
    A.at<double>(i, 2) = 1;
    y.at<double>(i) = -(pts[i].x * pts[i].x + pts[i].y * pts[i].y);
  }
  if (!cv::solve(A, y, p, cv::DECOMP_SVD)) return std::nullopt;
  const double u = -p.at<double>(0) / 2, v = -p.at<double>(1) / 2;
  const double rr = u * u + v * v - p.at<double>(2);
  if (!(rr > 0)) return std::nullopt;
  return cv::Vec3d{u, v, std::sqrt(rr)};
}

// The Hough circle's centre refined (Hough's is on its accumulator's grid, 1-1.5 px): a circle
// through the drum's outer edge on 360 rays, fitted twice (points over 2 px off the first fit
// dropped). The outer edge lies a rim's width outside the inner wall all round, so the centre
// is unbiased; the radius stays Hough's (the inner wall, where material can be).
// The edge is taken on the image lightly smoothed (0.7 px): the Hough's 2 px blur moves the
// outer flank of a thin dark rim line outwards by about 1.5 px (the GranuDrum photos).
DrumCircle refineCentre(const cv::Mat& grey, DrumCircle c) {
  cv::Mat g;
  cv::GaussianBlur(grey, g, cv::Size(0, 0), 0.7);
  g.convertTo(g, CV_32F);
  const double band = std::max(4.0, 0.03 * c.radius);
  std::vector<cv::Point2d> pts;
  for (int k = 0; k < 360; ++k)
    if (auto p = outerEdge(g, c.centre, c.radius, k * std::numbers::pi / 180, band))
      pts.push_back(*p);
  auto fit = fitCircle(pts);
  if (!fit) return c;
  std::vector<cv::Point2d> kept;
  for (const cv::Point2d& p : pts)
    if (std::abs(std::hypot(p.x - (*fit)[0], p.y - (*fit)[1]) - (*fit)[2]) < 2) kept.push_back(p);
  if (kept.size() < pts.size() / 2) return c;
  fit = fitCircle(kept);
  if (!fit || std::hypot((*fit)[0] - c.centre.x, (*fit)[1] - c.centre.y) > band) return c;
  return {{(*fit)[0], (*fit)[1]}, c.radius};
}

}  // namespace

DrumCircle findDrumCircle(const cv::Mat& image) {
  const double side = std::min(image.cols, image.rows);
  if (side < 40) GT_INPUT_ERROR(InputLocation{}, "image too small for a drum");
  return findDrumCircle(image, 0.25 * side, 0.52 * side);
}

cv::Mat drumPhaseMask(const cv::Mat& image, const DrumResult& r, const DrumOptions& o) {
  const cv::Mat grey = smoothedGrey(image, o);
  const double level = 0.5 * (r.empty_level + r.material_level);
  const bool darker = r.material_level < r.empty_level;
  const double radius = r.circle.radius * (1 - o.inner_margin);
  cv::Mat mask = cv::Mat::zeros(grey.size(), CV_8U);
  for (int v = 0; v < grey.rows; ++v)
    for (int u = 0; u < grey.cols; ++u) {
      if (std::hypot(u - r.circle.centre.x, v - r.circle.centre.y) > radius) continue;
      const float g = grey.at<float>(v, u);
      mask.at<uchar>(v, u) = (darker ? g < level : g > level) ? 2 : 1;
    }
  return mask;
}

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
  return refineCentre(g, {{circles[0][0], circles[0][1]}, circles[0][2]});
}

DrumResult measureDrum(const cv::Mat& image, const DrumCircle& circle, double px_per_m,
                       const DrumOptions& o) {
  GT_ASSERT(px_per_m > 0);
  if (image.empty()) GT_INPUT_ERROR(InputLocation{}, "empty image");
  DrumResult r;
  r.circle = circle;
  const cv::Mat grey = smoothedGrey(image, o);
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
  r.fit = fitBetween(r, lo, hi);
  if (!r.fit.valid) GT_INPUT_ERROR(InputLocation{}, "free surface too short for a line fit");
  r.fit_x_min = lo;
  r.fit_x_max = hi;
  r.dynamic_angle = std::abs(r.fit.angle);
  r.dynamic_angle_stderr = r.fit.angle_stderr;
  r.rises_to_right = r.fit.slope > 0;
  fitThirds(r);
  r.occupied_fraction = occupiedFraction(drumPhaseMask(image, r, o));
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
