// Accuracy of the pile profile and flank angles on rendered piles of known geometry
// (issue 6: <= 0.5 deg clean at 0.25 mm/px; <= 1.5 deg with noise 10/255, 3 px blur and a 30 %
// illumination gradient; profile RMSE <= 1 mm).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "graintwin/core/units.h"
#include "graintwin/vision/pile_image.h"
#include "scenes.h"

using namespace graintwin;
using namespace graintwin::vision;

namespace {

struct PileCase {
  double left_deg, right_deg;  // true flank angles
  double height;               // m
};

struct Measured {
  PileImageResult result;
  PileProfile truth;  // envelope, centred on its own axis
};

constexpr double kPxPerM = 4000;  // 0.25 mm/px

Measured measure(const PileCase& c, const CameraEffects& effects, SegmentationMethod method,
                 unsigned seed, double camera_height_fraction = 0.3) {
  const scenes::Spheres pile =
      scenes::conePile(c.left_deg * units::deg, c.right_deg * units::deg, c.height, 1.0e-3, seed);
  const RenderCamera cam =
      scenes::sideCamera(600, 300, kPxPerM, 1.0, camera_height_fraction * c.height, 250);
  const Walls walls = scenes::slumpWalls();
  const cv::Mat photo = scenes::render(pile, walls, cam, effects);
  CameraEffects bg_effects = effects;
  bg_effects.noise_seed = effects.noise_seed + 1000;  // independent sensor noise
  const cv::Mat background = scenes::render({}, walls, cam, bg_effects);
  CameraModel camera;
  camera.mapping = PlaneMapping::fromScale(cam.pxPerMetreAtTarget());
  PileImageOptions options;
  options.segmentation.method = method;
  Measured m{
      measurePileImage(photo, method == SegmentationMethod::background ? background : cv::Mat(),
                       camera, options),
      {}};
  m.truth = centredOnAxis(scenes::envelope(pile, -0.09, 0.09, 0.25e-3));
  return m;
}

void report(const char* name, const PileCase& c, const Measured& m) {
  const auto& o = m.result.observables;
  std::printf(
      "%-34s L %.3f (true %.1f)  R %.3f (true %.1f)  stderr %.3f deg  H %.2f mm  RMSE %.3f mm\n",
      name, o.left.angle / units::deg, c.left_deg, o.right.angle / units::deg, c.right_deg,
      o.angle_fit_stderr / units::deg, o.pile_height / units::mm,
      scenes::profileRmse(m.result.profile, m.truth) / units::mm);
}

void requireAccuracy(const PileCase& c, const Measured& m, double angle_tol_deg) {
  const auto& o = m.result.observables;
  REQUIRE(o.left.valid);
  REQUIRE(o.right.valid);
  CHECK(std::abs(o.left.angle / units::deg - c.left_deg) <= angle_tol_deg);
  CHECK(std::abs(o.right.angle / units::deg - c.right_deg) <= angle_tol_deg);
  CHECK(scenes::profileRmse(m.result.profile, m.truth) <= 1.0 * units::mm);
  const double true_height = *std::max_element(m.truth.h.begin(), m.truth.h.end());
  CHECK(std::abs(o.pile_height - true_height) <= 1.0 * units::mm);
  // The standard error must cover the particle-scale roughness honestly: > 0, < 1 deg here.
  CHECK(o.angle_fit_stderr > 0);
  CHECK(o.angle_fit_stderr < 1.0 * units::deg);
}

}  // namespace

TEST_CASE("clean rendered piles: flank angles within 0.5 deg, profile RMSE within 1 mm",
          "[vision][pile][accuracy]") {
  const PileCase cases[] = {{35, 35, 0.040}, {30, 38, 0.035}, {26, 26, 0.030}};
  unsigned seed = 11;
  for (const PileCase& c : cases) {
    const Measured m = measure(c, {}, SegmentationMethod::background, seed++);
    report("clean, background subtraction", c, m);
    requireAccuracy(c, m, 0.5);
    CHECK(m.result.observables.warnings.empty());
  }
}

TEST_CASE("degraded rendered piles: within 1.5 deg with noise, 3 px blur, 30 % gradient",
          "[vision][pile][accuracy]") {
  CameraEffects fx;
  fx.noise_sigma = 10.0 / 255;
  fx.blur_sigma = 3.0;
  fx.illumination_gradient = 0.30;
  fx.gradient_angle = 0.3;
  fx.noise_seed = 7;
  const PileCase cases[] = {{35, 35, 0.040}, {30, 38, 0.035}};
  unsigned seed = 21;
  for (const PileCase& c : cases) {
    const Measured m = measure(c, fx, SegmentationMethod::background, seed++);
    report("degraded, background subtraction", c, m);
    requireAccuracy(c, m, 1.5);
  }
}

// Without a background frame: Otsu after dividing out the illumination. With the camera level
// with the base the image has two grey levels; from above, the base board is a third level
// (between coal and backdrop) that the three-class split must keep out of the pile.
TEST_CASE("degraded rendered pile without a background frame: Otsu with illumination fit",
          "[vision][pile][accuracy]") {
  CameraEffects fx;
  fx.noise_sigma = 10.0 / 255;
  fx.blur_sigma = 3.0;
  fx.illumination_gradient = 0.30;
  fx.gradient_angle = 2.0;
  fx.vignetting = 0.15;
  fx.noise_seed = 9;
  const PileCase c{33, 36, 0.038};
  for (double camera_height : {0.0, 0.3}) {
    const Measured m = measure(c, fx, SegmentationMethod::otsu, 31, camera_height);
    report(
        camera_height == 0 ? "degraded, Otsu, camera level" : "degraded, Otsu, base board in view",
        c, m);
    requireAccuracy(c, m, 1.5);
  }
}

// Adaptive thresholding: a local mean threshold for lighting too uneven for one global level
// (here a 60 % gradient). The region comes from the outer contour, so holes where the local mean
// sinks into the material do not matter; edges keep their 50 % level.
TEST_CASE("adaptive threshold under a 60 % illumination gradient", "[vision][pile][accuracy]") {
  CameraEffects fx;
  fx.noise_sigma = 5.0 / 255;
  fx.illumination_gradient = 0.60;
  fx.gradient_angle = 0.2;
  const PileCase c{34, 34, 0.036};
  const Measured m = measure(c, fx, SegmentationMethod::adaptive, 41, 0.0);
  report("adaptive, 60 % gradient", c, m);
  requireAccuracy(c, m, 1.5);
}
