#include "graintwin/vision/scale_targets.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"
#include "graintwin/vision/image_io.h"
#include "input_location.h"

namespace graintwin::vision {
namespace {

cv::Mat toGrey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat g;
  cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
  return g;
}

// Re-orients a pixel -> board homography so that X grows to the right and Y grows upwards in
// the image, whatever corner the detector started from.
cv::Matx33d orientRightUp(const cv::Matx33d& h, cv::Point2d at) {
  const PlaneMapping m = PlaneMapping::fromHomography(h);
  const cv::Point2d du = m.toPlane(at + cv::Point2d(1, 0)) - m.toPlane(at);
  const cv::Point2d dv = m.toPlane(at + cv::Point2d(0, 1)) - m.toPlane(at);
  cv::Matx33d p = cv::Matx33d::zeros();
  p(2, 2) = 1;
  if (std::abs(du.x) >= std::abs(du.y)) {
    p(0, 0) = du.x > 0 ? 1 : -1;
    p(1, 1) = dv.y < 0 ? 1 : -1;
  } else {
    p(0, 1) = du.y > 0 ? 1 : -1;
    p(1, 0) = dv.x < 0 ? 1 : -1;
  }
  return p * h;
}

const std::map<std::string, int>& arucoDictionaries() {
  using namespace cv::aruco;
  static const std::map<std::string, int> d = {{"DICT_4X4_50", DICT_4X4_50},
                                               {"DICT_4X4_100", DICT_4X4_100},
                                               {"DICT_4X4_250", DICT_4X4_250},
                                               {"DICT_4X4_1000", DICT_4X4_1000},
                                               {"DICT_5X5_50", DICT_5X5_50},
                                               {"DICT_5X5_100", DICT_5X5_100},
                                               {"DICT_5X5_250", DICT_5X5_250},
                                               {"DICT_5X5_1000", DICT_5X5_1000},
                                               {"DICT_6X6_50", DICT_6X6_50},
                                               {"DICT_6X6_100", DICT_6X6_100},
                                               {"DICT_6X6_250", DICT_6X6_250},
                                               {"DICT_6X6_1000", DICT_6X6_1000},
                                               {"DICT_7X7_50", DICT_7X7_50},
                                               {"DICT_7X7_100", DICT_7X7_100},
                                               {"DICT_7X7_250", DICT_7X7_250},
                                               {"DICT_7X7_1000", DICT_7X7_1000},
                                               {"DICT_ARUCO_ORIGINAL", DICT_ARUCO_ORIGINAL}};
  return d;
}

// Sub-pixel position where `p` crosses `level` between samples i and i + 1.
double crossing(const std::vector<double>& p, int i, double level) {
  const double a = p[i], b = p[i + 1];
  return i + (b == a ? 0.5 : (level - a) / (b - a));
}

}  // namespace

PlaneMapping mappingFromCheckerboard(const cv::Mat& image, cv::Size inner_corners,
                                     double square_size) {
  GT_ASSERT(square_size > 0);
  const cv::Mat grey = toGrey(image);
  std::vector<cv::Point2f> corners;
  bool found = false;
  // The sector-based detector gives sub-pixel corners; normalising the image can hurt it, so it
  // is only the last resort before the classic detector.
  for (int flags : {cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY, int(cv::CALIB_CB_ACCURACY),
                    cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE})
    if (!found) found = cv::findChessboardCornersSB(grey, inner_corners, corners, flags);
  if (!found) {
    found = cv::findChessboardCorners(grey, inner_corners, corners,
                                      cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
    if (found)
      cv::cornerSubPix(grey, corners, {5, 5}, {-1, -1},
                       {cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3});
  }
  if (!found)
    GT_INPUT_ERROR(atKey("camera.scale_reference"),
                   "no checkerboard with " + std::to_string(inner_corners.width) + "x" +
                       std::to_string(inner_corners.height) + " inner corners found in the image");
  std::vector<cv::Point2f> board;
  for (int j = 0; j < inner_corners.height; ++j)
    for (int i = 0; i < inner_corners.width; ++i)
      board.emplace_back(static_cast<float>(i * square_size), static_cast<float>(j * square_size));
  const cv::Mat h = cv::findHomography(corners, board, 0);
  if (h.empty()) throw Error("checkerboard homography failed", GT_CODE_LOCATION);
  cv::Point2d centre{0, 0};
  for (const auto& c : corners) centre += cv::Point2d(c.x, c.y) / double(corners.size());
  return PlaneMapping::fromHomography(orientRightUp(cv::Matx33d(h), centre));
}

double scaleFromAruco(const cv::Mat& image, const std::string& dictionary, double marker_size) {
  GT_ASSERT(marker_size > 0);
  const auto it = arucoDictionaries().find(dictionary);
  if (it == arucoDictionaries().end()) {
    std::string list;
    for (const auto& [name, id] : arucoDictionaries()) list += (list.empty() ? "" : ", ") + name;
    GT_INPUT_ERROR(atKey("camera.scale_reference.dictionary"),
                   "unknown ArUco dictionary '" + dictionary + "'; known: " + list);
  }
  auto dict = cv::aruco::getPredefinedDictionary(it->second);
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(toGrey(image), dict, corners, ids, params);
  if (ids.empty())
    GT_INPUT_ERROR(atKey("camera.scale_reference"),
                   "no ArUco marker of " + dictionary + " found in the image");
  double side_sum = 0;
  int sides = 0;
  for (const auto& c : corners)
    for (int k = 0; k < 4; ++k) {
      side_sum += cv::norm(c[k] - c[(k + 1) % 4]);
      ++sides;
    }
  return side_sum / sides / marker_size;
}

double scaleFromReferenceWidth(const cv::Mat& image, cv::Rect band, double true_width) {
  GT_ASSERT(true_width > 0);
  const InputLocation where = atKey("camera.scale_reference.band_px");
  if ((band & cv::Rect(0, 0, image.cols, image.rows)) != band || band.width < 8)
    GT_INPUT_ERROR(where, "reference band lies outside the image or is narrower than 8 px");
  cv::Mat column_mean;
  cv::reduce(toGrey(image)(band), column_mean, 0, cv::REDUCE_AVG, CV_64F);
  std::vector<double> p(column_mean.begin<double>(), column_mean.end<double>());
  std::vector<double> sorted = p;
  std::sort(sorted.begin(), sorted.end());
  const double lo = sorted[sorted.size() / 10], hi = sorted[sorted.size() * 9 / 10];
  if (hi - lo < 10) GT_INPUT_ERROR(where, "no reference object: the band has no contrast");
  // The object is the longest run on one side of the mid level that touches neither band end.
  double level = 0.5 * (lo + hi);
  int best_a = -1, best_b = -1;
  for (int pass = 0; pass < 2; ++pass) {
    best_a = best_b = -1;
    const bool inside_low = p.front() > level;  // backdrop at the ends decides the object side
    int start = -1;
    for (int i = 0; i <= int(p.size()); ++i) {
      const bool in = i < int(p.size()) && ((p[i] < level) == inside_low);
      if (in && start < 0) start = i;
      if (!in && start >= 0) {
        if (start > 0 && i < int(p.size()) && i - start > best_b - best_a)
          best_a = start, best_b = i;
        start = -1;
      }
    }
    if (best_a < 0) GT_INPUT_ERROR(where, "no reference object with two edges inside the band");
    // Refine the level from the two phases' medians.
    std::vector<double> in(p.begin() + best_a, p.begin() + best_b), out;
    for (int i = 0; i < int(p.size()); ++i)
      if (i < best_a - 3 || i > best_b + 3) out.push_back(p[i]);
    std::nth_element(in.begin(), in.begin() + in.size() / 2, in.end());
    if (out.empty()) break;
    std::nth_element(out.begin(), out.begin() + out.size() / 2, out.end());
    level = 0.5 * (in[in.size() / 2] + out[out.size() / 2]);
  }
  const double left = crossing(p, best_a - 1, level);
  const double right = crossing(p, best_b - 1, level);
  return (right - left) / true_width;
}

void resolveScale(CameraModel& camera, const cv::Mat& image) {
  if (camera.mapping.valid()) return;
  const ScaleTarget& t = camera.scale_target;
  if (t.kind == ScaleTarget::Kind::none)
    GT_INPUT_ERROR(atKey("camera.mm_per_px"),
                   "no scale given or found: set camera.mm_per_px (or px_per_mm) or a "
                   "camera.scale_reference in the manifest, or pass --scale PX_PER_MM");
  if (t.image.empty() && image.empty())
    GT_INPUT_ERROR(atKey("camera.scale_reference.image"),
                   "the scale reference must be measured in an image: give "
                   "camera.scale_reference.image or a frame");
  const cv::Mat target_image = t.image.empty() ? image : loadImage(t.image);
  switch (t.kind) {
    case ScaleTarget::Kind::checkerboard:
      camera.mapping = mappingFromCheckerboard(target_image, t.inner_corners, t.square_size);
      break;
    case ScaleTarget::Kind::aruco:
      camera.mapping =
          PlaneMapping::fromScale(scaleFromAruco(target_image, t.aruco_dictionary, t.marker_size));
      break;
    case ScaleTarget::Kind::reference:
      camera.mapping = PlaneMapping::fromScale(
          scaleFromReferenceWidth(target_image, t.reference_band, t.reference_width));
      break;
    case ScaleTarget::Kind::none:
      break;
  }
}

}  // namespace graintwin::vision
