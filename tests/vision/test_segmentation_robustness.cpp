// Segmentation in the conditions of a lab: perspex tube halves in view, shadows, a motion-blurred
// photo, lens distortion; and the refusals: no pile, no contrast, a flat layer with no flank.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "graintwin/vision/observables_json.h"
#include "graintwin/vision/overlay.h"
#include "graintwin/vision/pile_image.h"
#include "graintwin/vision/undistorter.h"
#include "scenes.h"

using namespace graintwin;
using namespace graintwin::vision;

namespace {

constexpr double kPxPerM = 4000;

RenderCamera camera() {
  return scenes::sideCamera(600, 300, kPxPerM, 1.0, 0.012, 250);
}

CameraModel model() {
  CameraModel m;
  m.mapping = PlaneMapping::fromScale(kPxPerM);
  return m;
}

// The two halves of a 60 mm perspex tube after release, swung out to the sides of the pile.
void addTubeHalves(Walls& w) {
  for (int side : {-1, 1}) {
    WallCylinder half;
    half.base = {side * 0.085, 0.0, 0.0};
    half.axis = {0, 0, 1};
    half.ref = {double(side), 0, 0};
    half.radius = 0.030;
    half.length = 0.15;
    half.arc_from = -0.5 * std::numbers::pi;
    half.arc_to = 0.5 * std::numbers::pi;
    half.colour = {0.75f, 0.85f, 0.9f};
    half.opacity = 0.25;
    w.cylinders.push_back(half);
  }
}

double angleError(const PileObservables& o, double left_deg, double right_deg) {
  return std::max(std::abs(o.left.angle / units::deg - left_deg),
                  std::abs(o.right.angle / units::deg - right_deg));
}

}  // namespace

TEST_CASE("perspex tube halves in view (in photo and background) do not disturb the angles",
          "[vision][segmentation]") {
  const scenes::Spheres pile = scenes::conePile(34 * units::deg, 34 * units::deg, 0.040, 1e-3, 5);
  Walls walls = scenes::slumpWalls();
  addTubeHalves(walls);
  CameraEffects fx;
  fx.noise_sigma = 4.0 / 255;
  const cv::Mat photo = scenes::render(pile, walls, camera(), fx);
  fx.noise_seed = 99;
  const cv::Mat background = scenes::render({}, walls, camera(), fx);
  const PileImageResult r = measurePileImage(photo, background, model(), {});
  std::printf("tube halves: left %.3f right %.3f deg (true 34)\n",
              r.observables.left.angle / units::deg, r.observables.right.angle / units::deg);
  CHECK(angleError(r.observables, 34, 34) <= 0.5);
}

TEST_CASE("a shadow on the backdrop is not taken for material", "[vision][segmentation]") {
  const scenes::Spheres pile = scenes::conePile(34 * units::deg, 34 * units::deg, 0.040, 1e-3, 6);
  const Walls walls = scenes::slumpWalls();
  Walls shadowed = walls;
  // A neutral translucent sheet just in front of the backdrop, right of and above the right
  // flank: it darkens the backdrop to ~60 % without changing its colour, like a shadow.
  shadowed.rects.push_back({{0.03, 0.24, 0.04}, {0.03, 0, 0}, {0, 0, 0.03}, {0, 0, 0}, {}, 0, 0.4});
  const cv::Mat photo = scenes::render(pile, shadowed, camera(), {});
  const cv::Mat background = scenes::render({}, walls, camera(), {});
  PileImageOptions o;
  const PileImageResult r = measurePileImage(photo, background, model(), o);
  std::printf("shadow: left %.3f right %.3f deg (true 34), %d shadow pixels removed\n",
              r.observables.left.angle / units::deg, r.observables.right.angle / units::deg,
              r.segmentation.shadow_pixels);
  CHECK(r.segmentation.shadow_pixels > 1000);
  CHECK(angleError(r.observables, 34, 34) <= 0.5);
  // Without shadow suppression the shadow joins the pile and the right flank is wrong (more than
  // 2 deg off, or refused as no pile): the test above can fail.
  o.segmentation.suppress_shadows = false;
  bool wrong = false;
  try {
    wrong = angleError(measurePileImage(photo, background, model(), o).observables, 34, 34) > 2.0;
  } catch (const InputError&) {
    wrong = true;
  }
  CHECK(wrong);
}

TEST_CASE("motion blur of a still-settling pile: within 1.5 deg", "[vision][segmentation]") {
  const scenes::Spheres pile = scenes::conePile(31 * units::deg, 36 * units::deg, 0.036, 1e-3, 8);
  const Walls walls = scenes::slumpWalls();
  CameraEffects fx;
  fx.motion_blur_length = 6;
  fx.motion_blur_angle = 0.4;
  fx.noise_sigma = 6.0 / 255;
  const cv::Mat photo = scenes::render(pile, walls, camera(), fx);
  CameraEffects bg;
  bg.noise_sigma = 6.0 / 255;
  bg.noise_seed = 3;
  const cv::Mat background = scenes::render({}, walls, camera(), bg);
  const PileImageResult r = measurePileImage(photo, background, model(), {});
  std::printf("motion blur: left %.3f (true 31) right %.3f (true 36) deg\n",
              r.observables.left.angle / units::deg, r.observables.right.angle / units::deg);
  CHECK(angleError(r.observables, 31, 36) <= 1.5);
}

TEST_CASE("lens distortion is corrected from the intrinsics", "[vision][segmentation]") {
  const scenes::Spheres pile = scenes::conePile(35 * units::deg, 35 * units::deg, 0.040, 1e-3, 12);
  const RenderCamera cam = camera();
  const Walls walls = scenes::slumpWalls();
  const cv::Mat ideal = scenes::render(pile, walls, cam, {});
  const cv::Mat ideal_bg = scenes::render({}, walls, cam, {});
  Intrinsics in;
  in.camera_matrix = cv::Matx33d(cam.focal_px, 0, 299.5, 0, cam.focal_px, cam.cy, 0, 0, 1);
  // Barrel distortion: normalised corner radius^2 is 0.007 here, k1 = -8 moves corners by 5.6 %.
  in.distortion = {-8.0, 0, 0, 0, 0};
  // Distort: each distorted pixel samples the ideal image where its undistorted point lies.
  cv::Mat map(ideal.size(), CV_32FC2);
  std::vector<cv::Point2f> px, und;
  for (int y = 0; y < ideal.rows; ++y)
    for (int x = 0; x < ideal.cols; ++x) px.emplace_back(float(x), float(y));
  cv::undistortPoints(px, und, in.camera_matrix, in.distortion, cv::noArray(), in.camera_matrix);
  for (int y = 0; y < ideal.rows; ++y)
    for (int x = 0; x < ideal.cols; ++x) map.at<cv::Vec2f>(y, x) = und[y * ideal.cols + x];
  cv::Mat photo, background;
  cv::remap(ideal, photo, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::remap(ideal_bg, background, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  CameraModel m = model();
  const PileImageResult raw = measurePileImage(photo, background, m, {});
  m.intrinsics = in;
  Undistorter u(in);
  const PileImageResult fixed = measurePileImage(u.apply(photo), u.apply(background), m, {});
  const double raw_error = angleError(raw.observables, 35, 35);
  const double fixed_error = angleError(fixed.observables, 35, 35);
  std::printf("distortion: error %.3f deg uncorrected, %.3f deg corrected\n", raw_error,
              fixed_error);
  CHECK(raw_error > 0.3);     // the distortion matters at this accuracy ...
  CHECK(fixed_error <= 0.1);  // ... and the correction removes it
}

TEST_CASE("no pile, no contrast and flat layers are refused or flagged, never 0 deg",
          "[vision][segmentation][badinput]") {
  const Walls walls = scenes::slumpWalls();
  CameraEffects fx;
  fx.noise_sigma = 3.0 / 255;
  const cv::Mat background = scenes::render({}, walls, camera(), fx);
  fx.noise_seed = 2;
  const cv::Mat empty_photo = scenes::render({}, walls, camera(), fx);
  REQUIRE_THROWS_AS(measurePileImage(empty_photo, background, model(), {}), InputError);
  REQUIRE_THROWS_WITH(measurePileImage(empty_photo, background, model(), {}),
                      Catch::Contains("no material found"));
  // No scale.
  REQUIRE_THROWS_WITH(measurePileImage(empty_photo, background, CameraModel{}, {}),
                      Catch::Contains("no scale"));
  // Background of another size.
  REQUIRE_THROWS_WITH(
      measurePileImage(empty_photo, background(cv::Rect(0, 0, 300, 300)), model(), {}),
      Catch::Contains("background frame is 300x300"));
  // A flat layer of material: not a pile, refused as such (no angle that looks valid).
  scenes::Spheres layer;
  for (double x = -0.05; x <= 0.05; x += 0.0015)
    for (double y = -0.01; y <= 0.01; y += 0.0015)
      for (double z = 0.001; z < 0.006; z += 0.0017)
        layer.add({x, y, z}, 0.001, {0.15f, 0.15f, 0.15f});
  const cv::Mat flat = scenes::render(layer, walls, camera(), {});
  REQUIRE_THROWS_WITH(measurePileImage(flat, background, model(), {}),
                      Catch::Contains("not a pile"));
  // A layer too thin to be a pile is refused outright.
  scenes::Spheres thin;
  for (double x = -0.05; x <= 0.05; x += 0.0008)
    thin.add({x, 0, 0.0005}, 0.0005, {0.15f, 0.15f, 0.15f});
  REQUIRE_THROWS_WITH(
      measurePileImage(scenes::render(thin, walls, camera(), {}), background, model(), {}),
      Catch::Contains("no pile found"));
}

TEST_CASE("observables JSON uses the observables.md keys and mm/deg; overlay draws",
          "[vision][json]") {
  const scenes::Spheres pile = scenes::conePile(35 * units::deg, 35 * units::deg, 0.040, 1e-3, 13);
  const Walls walls = scenes::slumpWalls();
  const cv::Mat photo = scenes::render(pile, walls, camera(), {});
  const cv::Mat background = scenes::render({}, walls, camera(), {});
  const PileImageResult r = measurePileImage(photo, background, model(), {});
  const nlohmann::json j = pileObservablesJson(r.observables, r.profile);
  for (const char* key : {"pile_height_mm", "base_diameter_mm", "angle_left_deg", "angle_right_deg",
                          "angle_of_repose_deg", "angle_fit_stderr_deg", "profile", "warnings"})
    CHECK(j.contains(key));
  CHECK(j["pile_height_mm"].get<double>() == Approx(40).margin(1.0));
  CHECK(j["angle_of_repose_deg"].get<double>() == Approx(35).margin(0.5));
  // Base diameter of a 40 mm, 35 deg cone: 2 * 40 / tan 35 = 114.3 mm (spheres add ~1 mm).
  CHECK(j["base_diameter_mm"].get<double>() == Approx(114.3).margin(3.0));
  const auto& x = j["profile"]["x_mm"];
  REQUIRE(x.size() > 100);
  CHECK(x[1].get<double>() - x[0].get<double>() == Approx(1.0));
  const std::string csv = profileCsv(r.profile);
  CHECK(csv.rfind("x_mm,h_mm\n", 0) == 0);
  const cv::Mat overlay = drawPileOverlay(photo, r, model().mapping);
  REQUIRE(overlay.size() == photo.size());
  // The fitted lines are drawn in red on the flanks.
  cv::Mat red;
  cv::inRange(overlay, cv::Scalar(0, 0, 200), cv::Scalar(60, 60, 255), red);
  CHECK(cv::countNonZero(red) > 200);
}

TEST_CASE("a camera rolled by 3 deg: heights are measured from the base line found in the image",
          "[vision][segmentation]") {
  const scenes::Spheres pile = scenes::conePile(33 * units::deg, 33 * units::deg, 0.036, 1e-3, 14);
  RenderCamera cam = scenes::sideCamera(600, 300, kPxPerM, 1.0, 0.012, 250);
  const double roll = 3 * units::deg;
  cam.up = {std::sin(roll), 0, std::cos(roll)};
  cam.cy = 150;
  cam.look_at = {0, 0, 0.02};
  cam.position = {0, -1.0, 0.02};
  const Walls walls = scenes::slumpWalls();
  const cv::Mat photo = scenes::render(pile, walls, cam, {});
  const cv::Mat background = scenes::render({}, walls, cam, {});
  const PileImageResult r = measurePileImage(photo, background, model(), {});
  std::printf("rolled camera: left %.3f right %.3f deg (true 33)\n",
              r.observables.left.angle / units::deg, r.observables.right.angle / units::deg);
  CHECK(angleError(r.observables, 33, 33) <= 0.5);
  bool warned = false;
  for (const auto& w : r.observables.warnings) warned |= w.find("tilted") != std::string::npos;
  CHECK(warned);
}
