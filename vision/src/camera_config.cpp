#include "graintwin/vision/camera_config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "graintwin/core/units.h"

namespace graintwin::vision {
namespace {

// Keys of the [camera] table. The names follow ingest's manifest reader (docs/manifest.md:
// fps, resolution_px, roi_px, mm_per_px, [camera.scale_reference] with kind "points" or
// "aruco"); the rest are vision's additions (docs/vision.md).
const std::vector<std::string> kCameraKeys = {
    "fps",        "resolution_px",   "mm_per_px", "px_per_mm", "roi_px", "base_row_px", "origin_px",
    "intrinsics", "scale_reference", "model",     "serial",    "lens",   "exposure_us", "notes"};
const std::vector<std::string> kIntrinsicsKeys = {"fx", "fy", "cx", "cy", "distortion"};
const std::vector<std::string> kReferenceKeys = {"kind",       "length_mm", "points_px",
                                                 "dictionary", "image",     "inner_corners",
                                                 "square_mm",  "band_px"};

void refuseUnknown(const ConfigTable& t, const std::vector<std::string>& valid) {
  for (const std::string& k : t.keys()) {
    if (std::find(valid.begin(), valid.end(), k) != valid.end()) continue;
    std::string list;
    for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
    t.fail(k, "unknown key; valid keys here: " + list);
  }
}

std::vector<int> integers(const ConfigTable& t, const std::string& key, size_t count, Range range) {
  const std::vector<double> v = t.numbers(key, range);
  if (v.size() != count)
    t.fail(key,
           "expected " + std::to_string(count) + " numbers, found " + std::to_string(v.size()));
  std::vector<int> out;
  for (double d : v) {
    if (d != std::round(d)) t.fail(key, "expected whole pixel numbers");
    out.push_back(static_cast<int>(d));
  }
  return out;
}

cv::Rect rectKey(const ConfigTable& t, const std::string& key) {
  const std::vector<int> r = integers(t, key, 4, Range::nonNegative());
  if (r[2] <= 0 || r[3] <= 0) t.fail(key, "expected [x, y, width, height] with positive size");
  return {r[0], r[1], r[2], r[3]};
}

Intrinsics intrinsicsFrom(const ConfigTable& t) {
  refuseUnknown(t, kIntrinsicsKeys);
  Intrinsics in;
  const double fx = t.number("fx", Range::positive());
  const double fy = t.number("fy", Range::positive());
  const double cx = t.number("cx", Range::any());
  const double cy = t.number("cy", Range::any());
  in.camera_matrix = cv::Matx33d(fx, 0, cx, 0, fy, cy, 0, 0, 1);
  if (t.contains("distortion")) {
    in.distortion = t.numbers("distortion");
    const size_t n = in.distortion.size();
    if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
      t.fail("distortion",
             "expected 4, 5, 8, 12 or 14 coefficients (OpenCV order), found " + std::to_string(n));
  }
  return in;
}

// [camera.scale_reference]: either a scale now (two points a known length apart) or a target to
// measure in an image (ArUco marker, checkerboard, object of known width).
ScaleTarget targetFrom(const ConfigTable& t, const std::string& base_dir, double& px_per_m) {
  refuseUnknown(t, kReferenceKeys);
  ScaleTarget s;
  const std::string kind = t.choice("kind", {"points", "aruco", "checkerboard", "reference_width"});
  if (kind == "points") {
    const double length = t.number("length_mm", Range::positive()) * units::mm;
    const std::vector<double> p = t.numbers("points_px", Range::nonNegative());
    if (p.size() != 4)
      t.fail("points_px",
             "expected [x1, y1, x2, y2], found " + std::to_string(p.size()) + " numbers");
    const double distance = std::hypot(p[2] - p[0], p[3] - p[1]);
    if (distance < 1) t.fail("points_px", "the two points must be at least 1 px apart");
    px_per_m = distance / length;
  } else if (kind == "aruco") {
    s.kind = ScaleTarget::Kind::aruco;
    s.aruco_dictionary = t.string("dictionary", "DICT_4X4_50");
    s.marker_size = t.number("length_mm", Range::positive()) * units::mm;
  } else if (kind == "checkerboard") {
    s.kind = ScaleTarget::Kind::checkerboard;
    const std::vector<int> c = integers(t, "inner_corners", 2, Range::closed(2, 1000));
    s.inner_corners = {c[0], c[1]};
    s.square_size = t.number("square_mm", Range::positive()) * units::mm;
  } else {
    s.kind = ScaleTarget::Kind::reference;
    s.reference_width = t.number("length_mm", Range::positive()) * units::mm;
    s.reference_band = rectKey(t, "band_px");
  }
  if (t.contains("image")) {
    std::filesystem::path p = t.string("image");
    if (p.is_relative() && !base_dir.empty()) p = std::filesystem::path(base_dir) / p;
    s.image = p.string();
  }
  return s;
}

}  // namespace

CameraModel cameraFromConfig(const ConfigTable& t, const std::string& base_dir) {
  refuseUnknown(t, kCameraKeys);
  CameraModel cam;
  cam.fps = t.number("fps", 0.0, Range::nonNegative());
  for (const char* k : {"model", "serial", "lens", "notes"})
    if (t.contains(k)) (void)t.string(k);
  if (t.contains("exposure_us")) (void)t.number("exposure_us", Range::positive());
  if (t.contains("resolution_px")) {
    const std::vector<int> r = integers(t, "resolution_px", 2, Range::closed(1, 65536));
    cam.resolution = cv::Size(r[0], r[1]);
  }
  if (t.contains("roi_px")) {
    cam.roi = rectKey(t, "roi_px");
    if (cam.resolution &&
        (cam.roi->br().x > cam.resolution->width || cam.roi->br().y > cam.resolution->height))
      t.fail("roi_px", "region of interest extends beyond camera.resolution_px");
  }
  if (t.contains("base_row_px")) {
    cam.base_row = t.number("base_row_px", Range::nonNegative());
    // As ingest's manifest reader: a row of the image, [0, height).
    if (cam.resolution && *cam.base_row >= cam.resolution->height) {
      std::ostringstream s;
      s << "expected a row of the " << cam.resolution->width << " x " << cam.resolution->height
        << " px image (resolution_px), in [0, " << cam.resolution->height << "), found "
        << *cam.base_row << ": the base row lies below the image";
      t.fail("base_row_px", s.str());
    }
  }
  if (t.contains("intrinsics")) cam.intrinsics = intrinsicsFrom(t.table("intrinsics"));
  const int given = int(t.contains("px_per_mm")) + int(t.contains("mm_per_px")) +
                    int(t.contains("scale_reference"));
  if (given > 1)
    t.fail("mm_per_px",
           "give the scale once, not both: mm_per_px, px_per_mm or a "
           "[camera.scale_reference] table");
  cv::Point2d origin{0, 0};
  if (t.contains("origin_px")) {
    const std::vector<double> o = t.numbers("origin_px");
    if (o.size() != 2) t.fail("origin_px", "expected [u, v]");
    origin = {o[0], o[1]};
  }
  double px_per_m = 0;
  if (t.contains("px_per_mm")) px_per_m = t.number("px_per_mm", Range::positive()) / units::mm;
  if (t.contains("mm_per_px"))
    px_per_m = 1.0 / (t.number("mm_per_px", Range::positive()) * units::mm);
  if (t.contains("scale_reference"))
    cam.scale_target = targetFrom(t.table("scale_reference"), base_dir, px_per_m);
  if (px_per_m > 0) cam.mapping = PlaneMapping::fromScale(px_per_m, origin);
  return cam;
}

CameraModel cameraFromManifest(const std::string& manifest_path) {
  const ConfigTable root = ConfigTable::fromFile(manifest_path);
  if (!root.contains("camera"))
    GT_INPUT_ERROR(root.locate("camera"), "the manifest has no [camera] table");
  const std::string dir = std::filesystem::path(manifest_path).parent_path().string();
  return cameraFromConfig(root.table("camera"), dir);
}

}  // namespace graintwin::vision
