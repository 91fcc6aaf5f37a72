// Rotating drum: the circle, the free surface and the dynamic angle within 1 deg on rendered
// drums, single frames and time averages (a grey band whose 50 % level is the surface).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "graintwin/vision/drum.h"
#include "scenes.h"

using namespace graintwin;
using namespace graintwin::vision;

namespace {

constexpr double kDrumRadius = 0.075;  // m
constexpr double kParticle = 1.5e-3;   // m

RenderCamera drumCamera() {
  RenderCamera c;
  c.width = 420;
  c.height = 420;
  c.position = {0, -1.0, 0};
  c.look_at = {0, 0, 0};
  c.focal_px = 2400;  // 2.4 px/mm at the drum's front face
  return c;
}

cv::Mat renderDrum(double angle, double offset, unsigned seed, double noise) {
  const scenes::Spheres fill = scenes::drumFill(kDrumRadius, angle, offset, kParticle, seed);
  CameraEffects fx;
  fx.noise_sigma = noise;
  fx.noise_seed = seed;
  return scenes::render(fill, scenes::drumWalls(kDrumRadius), drumCamera(), fx, 2);
}

}  // namespace

TEST_CASE("drum circle found by Hough within 1.5 px", "[vision][drum]") {
  const cv::Mat img = renderDrum(30 * units::deg, -0.01, 1, 5.0 / 255);
  const RenderCamera cam = drumCamera();
  const double r_px = kDrumRadius * cam.focal_px / 1.0;
  const DrumCircle c = findDrumCircle(img, 0.8 * r_px, 1.1 * r_px);
  std::printf("drum circle: centre (%.2f, %.2f) r %.2f px (true (209.5, 209.5) r %.2f)\n",
              c.centre.x, c.centre.y, c.radius, r_px);
  CHECK(c.centre.x == Approx(209.5).margin(1.5));
  CHECK(c.centre.y == Approx(209.5).margin(1.5));
  CHECK(c.radius == Approx(r_px).margin(1.5));
  REQUIRE_THROWS_AS(findDrumCircle(cv::Mat(200, 200, CV_8UC3, cv::Scalar::all(128)), 50, 90),
                    InputError);
}

TEST_CASE("dynamic angle within 1 deg on single rendered frames", "[vision][drum]") {
  const RenderCamera cam = drumCamera();
  const double px_per_m = cam.pxPerMetreAtTarget();
  const DrumCircle circle{{209.5, 209.5}, kDrumRadius * px_per_m};
  for (double angle_deg : {-35.0, 28.0, 40.0}) {
    const cv::Mat img =
        renderDrum(angle_deg * units::deg, -0.005, unsigned(angle_deg + 100), 6.0 / 255);
    const DrumResult r = measureDrum(img, circle, px_per_m);
    std::printf("drum single frame: %.3f deg (true %.1f), stderr %.3f, %d points\n",
                (r.rises_to_right ? 1 : -1) * r.dynamic_angle / units::deg, angle_deg,
                r.dynamic_angle_stderr / units::deg, r.fit.points);
    CHECK(std::abs(r.dynamic_angle / units::deg - std::abs(angle_deg)) <= 1.0);
    CHECK(r.rises_to_right == (angle_deg > 0));
    CHECK(r.fit.points > 50);
  }
}

TEST_CASE("dynamic angle within 1 deg on a time-averaged drum (50 % level of the band)",
          "[vision][drum]") {
  const RenderCamera cam = drumCamera();
  const double px_per_m = cam.pxPerMetreAtTarget();
  // 16 frames: the surface fluctuates by +-2 deg and +-2 mm about 32 deg, new packings each time.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  cv::Mat sum;
  double mean_angle = 0;
  const int frames = 16;
  for (int k = 0; k < frames; ++k) {
    const double a = (32 + 2 * u(rng)) * units::deg;
    mean_angle += a / frames;
    cv::Mat f;
    renderDrum(a, -0.004 + 0.002 * u(rng), 200 + k, 6.0 / 255).convertTo(f, CV_32FC3);
    if (sum.empty())
      sum = f;
    else
      sum += f;
  }
  cv::Mat average;
  sum.convertTo(average, CV_8UC3, 1.0 / frames);
  const DrumCircle circle =
      findDrumCircle(average, 0.8 * kDrumRadius * px_per_m, 1.1 * kDrumRadius * px_per_m);
  const DrumResult r = measureDrum(average, circle, px_per_m);
  std::printf("drum time average: %.3f deg (true mean %.3f), stderr %.3f\n",
              r.dynamic_angle / units::deg, mean_angle / units::deg,
              r.dynamic_angle_stderr / units::deg);
  CHECK(std::abs(r.dynamic_angle - mean_angle) <= 1.0 * units::deg);
  CHECK(r.rises_to_right);
}

TEST_CASE("bright material in a dark drum (inverted image)", "[vision][drum]") {
  const RenderCamera cam = drumCamera();
  const double px_per_m = cam.pxPerMetreAtTarget();
  const cv::Mat img = renderDrum(-31 * units::deg, -0.004, 77, 5.0 / 255);
  const cv::Mat inverted = cv::Scalar::all(255) - img;
  DrumOptions o;
  o.material_darker = false;
  const DrumResult r = measureDrum(inverted, {{209.5, 209.5}, kDrumRadius * px_per_m}, px_per_m, o);
  std::printf("drum, bright material: %.3f deg (true 31)\n", r.dynamic_angle / units::deg);
  CHECK(std::abs(r.dynamic_angle / units::deg - 31) <= 1.0);
  CHECK_FALSE(r.rises_to_right);
  // Read with the wrong polarity the "surface" is the edge of the empty part: a different line.
  CHECK_THROWS_AS(measureDrum(inverted, {{209.5, 209.5}, kDrumRadius * px_per_m}, px_per_m, {}),
                  InputError);
}

TEST_CASE("an empty drum has no free surface: refused", "[vision][drum]") {
  const RenderCamera cam = drumCamera();
  const double px_per_m = cam.pxPerMetreAtTarget();
  const cv::Mat img = scenes::render({}, scenes::drumWalls(kDrumRadius), cam, {}, 1);
  REQUIRE_THROWS_AS(measureDrum(img, {{209.5, 209.5}, kDrumRadius * px_per_m}, px_per_m),
                    InputError);
}
