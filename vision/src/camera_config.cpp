#include "graintwin/vision/camera_config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "graintwin/core/units.h"

namespace graintwin::vision {
namespace {

// Keys the vision reader uses, and descriptive keys it accepts and ignores.
const std::vector<std::string> kCameraKeys = {
    "fps", "resolution", "px_per_mm", "mm_per_px", "roi", "base_row_px", "origin_px",
    "intrinsics", "scale_target", "model", "serial", "lens", "exposure_us", "notes"};
const std::vector<std::string> kIntrinsicsKeys = {"fx", "fy", "cx", "cy", "distortion"};
const std::vector<std::string> kTargetKeys = {"kind",      "inner_corners", "square_mm",
                                              "dictionary", "marker_mm",     "width_mm",
                                              "band",       "image"};

void refuseUnknown(const ConfigTable& t, const std::vector<std::string>& valid) {
  for (const std::string& k : t.keys()) {
    if (std::find(valid.begin(), valid.end(), k) != valid.end()) continue;
    std::string list;
    for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
    t.fail(k, "unknown key; valid keys here: " + list);
  }
}

std::vector<int> integers(const ConfigTable& t, const std::string& key, size_t count,
                          Range range) {
  const std::vector<double> v = t.numbers(key, range);
  if (v.size() != count)
    t.fail(key, "expected " + std::to_string(count) + " numbers, found " +
                    std::to_string(v.size()));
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
      t.fail("distortion", "expected 4, 5, 8, 12 or 14 coefficients (OpenCV order), found " +
                               std::to_string(n));
  }
  return in;
}

ScaleTarget targetFrom(const ConfigTable& t, const std::string& base_dir) {
  refuseUnknown(t, kTargetKeys);
  ScaleTarget s;
  const std::string kind = t.choice("kind", {"checkerboard", "aruco", "reference"});
  if (kind == "checkerboard") {
    s.kind = ScaleTarget::Kind::checkerboard;
    const std::vector<int> c = integers(t, "inner_corners", 2, Range::closed(2, 1000));
    s.inner_corners = {c[0], c[1]};
    s.square_size = t.number("square_mm", Range::positive()) * units::mm;
  } else if (kind == "aruco") {
    s.kind = ScaleTarget::Kind::aruco;
    s.aruco_dictionary = t.string("dictionary", "DICT_4X4_50");
    s.marker_size = t.number("marker_mm", Range::positive()) * units::mm;
  } else {
    s.kind = ScaleTarget::Kind::reference;
    s.reference_width = t.number("width_mm", Range::positive()) * units::mm;
    s.reference_band = rectKey(t, "band");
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
  if (t.contains("resolution")) {
    const std::vector<int> r = integers(t, "resolution", 2, Range::closed(1, 100000));
    cam.resolution = cv::Size(r[0], r[1]);
  }
  if (t.contains("roi")) {
    cam.roi = rectKey(t, "roi");
    if (cam.resolution && (cam.roi->br().x > cam.resolution->width ||
                           cam.roi->br().y > cam.resolution->height))
      t.fail("roi", "region of interest extends beyond camera.resolution");
  }
  if (t.contains("base_row_px")) cam.base_row = t.number("base_row_px", Range::nonNegative());
  if (t.contains("intrinsics")) cam.intrinsics = intrinsicsFrom(t.table("intrinsics"));
  if (t.contains("px_per_mm") && t.contains("mm_per_px"))
    t.fail("mm_per_px", "give the scale once: px_per_mm or mm_per_px, not both");
  cv::Point2d origin{0, 0};
  if (t.contains("origin_px")) {
    const std::vector<double> o = t.numbers("origin_px");
    if (o.size() != 2) t.fail("origin_px", "expected [u, v]");
    origin = {o[0], o[1]};
  }
  double px_per_m = 0;
  if (t.contains("px_per_mm")) px_per_m = t.number("px_per_mm", Range::positive()) / units::mm;
  if (t.contains("mm_per_px")) px_per_m = 1.0 / (t.number("mm_per_px", Range::positive()) * units::mm);
  if (px_per_m > 0) cam.mapping = PlaneMapping::fromScale(px_per_m, origin);
  if (t.contains("scale_target")) {
    if (px_per_m > 0)
      t.fail("scale_target", "give either a scale (px_per_mm/mm_per_px) or a scale_target");
    cam.scale_target = targetFrom(t.table("scale_target"), base_dir);
  }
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
