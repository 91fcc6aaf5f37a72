// The GranuDrum's real photos (datasets/examples/granudrum-mcc/, measured, time-averaged): the
// drum circle and the free surface found with no centre or radius given, held to values
// measured here independently of the vision code:
//  - the rim: along 72 rays from the image centre, the outermost pixel darker than 200 (the
//    rim is a dark line on the white outside), a least-squares circle (Kasa) through them;
//  - the surface: per column, the first pixel from the top (inside 94 % of the rim's radius)
//    darker than the middle grey between the empty drum (the image's 90th percentile inside the
//    disk) and the powder (its 10th percentile), no smoothing or sub-pixel step; the dynamic
//    angle is a least-squares line over the middle half of the columns that have a surface.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "graintwin/core/units.h"
#include "graintwin/vision/drum.h"

using namespace graintwin;
using namespace graintwin::vision;

namespace {

constexpr double kMmPerPx = 84.0 / 406;  // the README's scale: 84 mm over 406 px
// The rim line's width: at the top of both photos the middle column reads 176, 125, 200, 247
// (rows 0-3): two dark pixels, then the lit drum. The scan's circle is the rim's outer edge.
constexpr double kRimWidth = 2;

cv::Mat photo(int rpm) {
  const std::string path = std::string(GRAINTWIN_SOURCE_DIR) +
                           "/datasets/examples/granudrum-mcc/gd_nature_" + std::to_string(rpm) +
                           "rpm_averaged.bmp";
  cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
  REQUIRE(!img.empty());
  return img;
}

struct Circle {
  double u = 0, v = 0, r = 0;  // px
};

// Kasa fit: u^2 + v^2 + a u + b v + c = 0 by least squares.
Circle circleThrough(const std::vector<cv::Point2d>& pts) {
  cv::Mat A(static_cast<int>(pts.size()), 3, CV_64F), y(static_cast<int>(pts.size()), 1, CV_64F);
  for (int i = 0; i < A.rows; ++i) {
    A.at<double>(i, 0) = pts[i].x;
    A.at<double>(i, 1) = pts[i].y;
    A.at<double>(i, 2) = 1;
    y.at<double>(i) = -(pts[i].x * pts[i].x + pts[i].y * pts[i].y);
  }
  cv::Mat p;
  cv::solve(A, y, p, cv::DECOMP_SVD);
  const double u = -p.at<double>(0) / 2, v = -p.at<double>(1) / 2;
  return {u, v, std::sqrt(u * u + v * v - p.at<double>(2))};
}

Circle rimByRays(const cv::Mat& g) {
  std::vector<cv::Point2d> rim;
  const double cu = 0.5 * (g.cols - 1), cv0 = 0.5 * (g.rows - 1);
  for (int k = 0; k < 72; ++k) {
    const double a = k * 5 * units::deg;
    for (double s = 0.75 * std::hypot(cu, cv0); s > 0; s -= 0.25) {
      const int u = static_cast<int>(std::lround(cu + s * std::cos(a)));
      const int v = static_cast<int>(std::lround(cv0 + s * std::sin(a)));
      if (u < 0 || v < 0 || u >= g.cols || v >= g.rows) continue;
      if (g.at<uchar>(v, u) < 200) {
        rim.push_back({double(u), double(v)});
        break;
      }
    }
  }
  REQUIRE(rim.size() == 72);
  return circleThrough(rim);
}

struct ScanSurface {
  std::vector<double> u, v;  // px
  double angle_deg = 0;      // magnitude, middle half of the columns
  double upper_deg = 0;      // magnitude, the third of the columns on the raised (left) side
  double lower_deg = 0;      // magnitude, the third on the low side
};

// Least-squares |angle| of the points [a, b) (deg).
double angleOver(const ScanSurface& s, size_t a, size_t b) {
  double su = 0, sv = 0, suu = 0, suv = 0;
  for (size_t i = a; i < b; ++i) {
    su += s.u[i], sv += s.v[i], suu += s.u[i] * s.u[i], suv += s.u[i] * s.v[i];
  }
  const double m = double(b - a), slope = (m * suv - su * sv) / (m * suu - su * su);
  return std::abs(std::atan(slope)) / units::deg;
}

double percentileInside(const cv::Mat& g, const Circle& c, double q) {
  std::vector<uchar> vals;
  for (int v = 0; v < g.rows; ++v)
    for (int u = 0; u < g.cols; ++u)
      if (std::hypot(u - c.u, v - c.v) < 0.9 * c.r) vals.push_back(g.at<uchar>(v, u));
  std::nth_element(vals.begin(), vals.begin() + vals.size() * q, vals.end());
  return vals[vals.size() * q];
}

ScanSurface surfaceByScan(const cv::Mat& g, const Circle& c) {
  const double level = 0.5 * (percentileInside(g, c, 0.9) + percentileInside(g, c, 0.1));
  const double r = 0.94 * (c.r - kRimWidth);
  ScanSurface s;
  for (int u = static_cast<int>(std::ceil(c.u - r)); u <= c.u + r; ++u) {
    const double half = std::sqrt(std::max(0.0, r * r - (u - c.u) * (u - c.u)));
    const int top = static_cast<int>(std::ceil(c.v - half)), bottom = static_cast<int>(c.v + half);
    if (g.at<uchar>(top, u) < level) continue;  // full column
    for (int v = top; v <= bottom; ++v)
      if (g.at<uchar>(v, u) < level) {
        s.u.push_back(u);
        s.v.push_back(v);
        break;
      }
  }
  const size_t n = s.u.size();
  s.angle_deg = angleOver(s, n / 4, 3 * n / 4);
  s.upper_deg = angleOver(s, 0, n / 3);
  s.lower_deg = angleOver(s, n - n / 3, n);
  return s;
}

}  // namespace

TEST_CASE("drum photos: circle found without a radius, as the rim scan finds it",
          "[vision][drum][photo]") {
  for (int rpm : {15, 45}) {
    const cv::Mat g = photo(rpm);
    const Circle rim = rimByRays(g);
    const DrumCircle c = findDrumCircle(g);
    std::printf(
        "drum photo %d rpm: vision centre (%.2f, %.2f) r %.2f px; rim scan (%.2f, %.2f) "
        "r %.2f px\n",
        rpm, c.centre.x, c.centre.y, c.radius, rim.u, rim.v, rim.r);
    CHECK(c.centre.x == Approx(rim.u).margin(0.5));
    CHECK(c.centre.y == Approx(rim.v).margin(0.5));
    // vision's radius is the inner wall's, the scan's the rim line's outer edge (2 px wide).
    CHECK(c.radius == Approx(rim.r - kRimWidth).margin(1.0));
    // The README: the image spans the drum's diameter, its centre at the image centre.
    CHECK(rim.u == Approx(202.5).margin(2.0));
    CHECK(rim.r == Approx(203).margin(3.0));
  }
}

TEST_CASE("drum photos: free surface and dynamic angle as the column scan finds them",
          "[vision][drum][photo]") {
  for (int rpm : {15, 45}) {
    const cv::Mat g = photo(rpm);
    const Circle rim = rimByRays(g);
    const ScanSurface scan = surfaceByScan(g, rim);
    const DrumCircle c = findDrumCircle(g);
    const DrumResult r = measureDrum(g, c, 1e3 / kMmPerPx);
    std::printf(
        "drum photo %d rpm: dynamic angle %.2f deg (scan %.2f), upper third %.2f, lower "
        "third %.2f deg, occupied %.3f, rises to the %s, %zu surface columns (scan %zu)\n",
        rpm, r.dynamic_angle / units::deg, scan.angle_deg, r.angle_upper / units::deg,
        r.angle_lower / units::deg, r.occupied_fraction, r.rises_to_right ? "right" : "left",
        r.surface_px.size(), scan.u.size());
    std::printf(
        "  scan: upper third %.2f, lower third %.2f deg, columns %.0f-%.0f (vision "
        "%.0f-%.0f)\n",
        scan.upper_deg, scan.lower_deg, scan.u.front(), scan.u.back(), r.surface_px.front().x,
        r.surface_px.back().x);
    CHECK(r.dynamic_angle / units::deg == Approx(scan.angle_deg).margin(0.5));
    CHECK_FALSE(r.rises_to_right);  // both photos: the powder is raised on the left
    // The surface's ends, where it meets the margin circle (the two circles differ by a pixel
    // or two, and the low end meets it at a shallow angle): within 5 px (1 mm).
    CHECK(r.surface_px.front().x == Approx(scan.u.front()).margin(5));
    CHECK(r.surface_px.back().x == Approx(scan.u.back()).margin(5));
    // Each surface point within 2 px of the scan's row in that column (the scan has no
    // sub-pixel step or smoothing; the steep part of the 45 rpm surface differs most).
    double worst = 0;
    for (const cv::Point2d& p : r.surface_px) {
      const auto it = std::find(scan.u.begin(), scan.u.end(), p.x);
      if (it == scan.u.end()) continue;
      worst = std::max(worst, std::abs(p.y - scan.v[it - scan.u.begin()]));
    }
    CHECK(worst < 2.0);
    // The S-shape: the thirds' angles. The low third ends where the surface runs along the
    // wall at a shallow angle, and the two ends differ by up to 3 px there: 1.5 deg.
    CHECK(r.angle_upper / units::deg == Approx(scan.upper_deg).margin(1.5));
    CHECK(r.angle_lower / units::deg == Approx(scan.lower_deg).margin(1.5));
    CHECK(r.occupied_fraction > 0.4);
    CHECK(r.occupied_fraction < 0.65);
  }
}
