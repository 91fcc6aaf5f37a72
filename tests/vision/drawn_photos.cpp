#include "drawn_photos.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace drawn {
namespace {

constexpr int kSuper = 4;
constexpr double kDeg = std::numbers::pi / 180;

// Image point (supersampled px, fixed point) of a scene point (mm from the image centre's base
// point, x right, z up), the camera rolled by `roll` about the image centre.
struct View {
  const PilePhoto& p;
  cv::Point at(double x_mm, double z_mm) const {
    const double cu = 0.5 * (p.width - 1), cv_ = 0.5 * (p.height - 1);
    const double du = x_mm * p.px_per_mm, dv = (p.base_row - cv_) - z_mm * p.px_per_mm;
    const double c = std::cos(p.roll_deg * kDeg), s = std::sin(p.roll_deg * kDeg);
    const double u = cu + c * du - s * dv, v = cv_ + s * du + c * dv;
    return {static_cast<int>(std::lround((u + 0.5) * kSuper - 0.5)),
            static_cast<int>(std::lround((v + 0.5) * kSuper - 0.5))};
  }
};

// The pile's outline: left toe, bumpy left flank, apex, bumpy right flank, right toe.
std::vector<cv::Point> pileOutline(const PilePhoto& p, const View& view) {
  const double tl = std::tan(p.left_deg * kDeg), tr = std::tan(p.right_deg * kDeg);
  const double x_left = p.apex_x_mm - p.height_mm / tl, x_right = p.apex_x_mm + p.height_mm / tr;
  std::vector<cv::Point> out;
  const double step = 0.25;    // mm along x
  auto bump = [&](double x) {  // particle-sized, zero mean over a few mm
    return p.bump_mm * std::sin(2 * std::numbers::pi * x / 2.1) * std::sin(x * 0.37 + 1);
  };
  for (double x = x_left; x < p.apex_x_mm; x += step)
    out.push_back(view.at(x, std::max(0.0, (x - x_left) * tl + bump(x))));
  out.push_back(view.at(p.apex_x_mm, p.height_mm));
  for (double x = p.apex_x_mm + step; x <= x_right; x += step)
    out.push_back(view.at(x, std::max(0.0, (x_right - x) * tr + bump(x))));
  out.push_back(view.at(x_right, 0));
  out.push_back(view.at(x_right, -0.01));
  out.push_back(view.at(x_left, -0.01));
  return out;
}

std::vector<cv::Point> box(const View& view, double x0, double x1, double z0, double z1) {
  return {view.at(x0, z0), view.at(x1, z0), view.at(x1, z1), view.at(x0, z1)};
}

}  // namespace

cv::Mat pilePhoto(const PilePhoto& p) {
  cv::Mat big(p.height * kSuper, p.width * kSuper, CV_8UC3, cv::Scalar::all(p.backdrop_grey));
  const View view{p};
  if (p.drum) {
    // A drum's charge: the lower part of a disk of radius 0.4 x the image height, below a chord
    // rising at left_deg to the right.
    const double r = 0.4 * p.height / p.px_per_mm;
    std::vector<cv::Point> charge;
    const double slope = std::tan(p.left_deg * kDeg);
    for (int k = 0; k <= 720; ++k) {
      const double a = 2 * std::numbers::pi * k / 720;
      const double x = r * std::cos(a), z = r * std::sin(a) + 0.5 * p.height_mm;
      if (z - 0.5 * p.height_mm <= slope * x) charge.push_back(view.at(x, z));
    }
    cv::circle(big, view.at(0, 0.5 * p.height_mm),
               static_cast<int>(1.05 * r * p.px_per_mm * kSuper), cv::Scalar::all(120), 3 * kSuper,
               cv::LINE_8, 0);
    cv::fillPoly(big, std::vector<std::vector<cv::Point>>{charge}, cv::Scalar::all(p.pile_grey),
                 cv::LINE_8, 0);
  } else {
    const double tl = std::tan(p.left_deg * kDeg), tr = std::tan(p.right_deg * kDeg);
    const double x_left = p.apex_x_mm - p.height_mm / tl, x_right = p.apex_x_mm + p.height_mm / tr;
    if (p.support == Support::plate)
      cv::fillConvexPoly(big,
                         box(view, -0.5 * p.plate_width_mm, 0.5 * p.plate_width_mm, -p.plate_mm, 0),
                         cv::Scalar::all(p.plate_grey));
    if (p.support == Support::pipe)
      cv::fillConvexPoly(big, box(view, x_left, x_right, -p.plate_mm, 0),
                         cv::Scalar::all(p.plate_grey));
    if (p.height_mm > 0)
      cv::fillPoly(big, std::vector<std::vector<cv::Point>>{pileOutline(p, view)},
                   cv::Scalar::all(p.pile_grey));
  }
  cv::Mat img;
  cv::resize(big, img, {p.width, p.height}, 0, 0, cv::INTER_AREA);
  // Uneven light: brightness falls linearly from the left edge to the right by light_gradient,
  // and a little towards the bottom; then sensor noise.
  cv::Mat f;
  img.convertTo(f, CV_32FC3);
  std::mt19937 rng(p.seed);
  std::normal_distribution<float> noise(0, static_cast<float>(p.noise_sigma));
  for (int y = 0; y < f.rows; ++y)
    for (int x = 0; x < f.cols; ++x) {
      const float light = static_cast<float>(1 - p.light_gradient * (double(x) / f.cols) -
                                             0.3 * p.light_gradient * double(y) / f.rows);
      cv::Vec3f& px = f.at<cv::Vec3f>(y, x);
      const float n = noise(rng);
      for (int c = 0; c < 3; ++c) px[c] = px[c] * light + n;
    }
  f.convertTo(img, CV_8UC3);
  return img;
}

}  // namespace drawn
