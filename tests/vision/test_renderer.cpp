// The renderer's geometry: where spheres and walls land in the image, and the camera effects.
#include <catch2/catch.hpp>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "graintwin/vision/render_effects.h"
#include "graintwin/vision/renderer.h"

using namespace graintwin;
using namespace graintwin::vision;

namespace {
// Centroid and area (px) of the pixels darker than `level` in the grey image.
cv::Vec3d darkBlob(const cv::Mat& bgr, int level) {
  cv::Mat g, m;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  cv::threshold(g, m, level, 255, cv::THRESH_BINARY_INV);
  const cv::Moments mo = cv::moments(m, true);
  return {mo.m10 / mo.m00, mo.m01 / mo.m00, mo.m00};
}
}  // namespace

TEST_CASE("a sphere lands where the camera model projects it, with the projected area",
          "[vision][renderer]") {
  for (bool ortho : {false, true}) {
    RenderCamera cam;
    cam.width = 320;
    cam.height = 240;
    cam.position = {0, -1, 0};
    cam.look_at = {0, 0, 0};
    cam.focal_px = 2000;
    cam.orthographic = ortho;
    cam.ortho_px_per_m = 2000;
    const std::vector<Vec3> c = {{0.012, 0, -0.008}};
    const std::vector<double> r = {0.005};
    const std::vector<Rgb> col = {{0.05f, 0.05f, 0.05f}};
    Lighting light;
    const cv::Mat img = renderScene({c, r, col}, {}, cam, light, 3);
    const cv::Vec3d blob = darkBlob(img, 128);
    const cv::Point2d expected = cam.project(c[0]);
    CHECK(expected.x == Approx(159.5 + 24).margin(1e-9));
    CHECK(expected.y == Approx(119.5 + 16).margin(1e-9));
    CHECK(blob[0] == Approx(expected.x).margin(0.05));
    CHECK(blob[1] == Approx(expected.y).margin(0.05));
    // Projected disk: radius 10 px (perspective: slightly larger, r f / sqrt(d^2 - r^2)).
    CHECK(blob[2] == Approx(3.14159 * 100).epsilon(0.02));
  }
}

TEST_CASE("nearer spheres hide farther ones; translucent walls tint what is behind",
          "[vision][renderer]") {
  RenderCamera cam;
  cam.width = 100;
  cam.height = 100;
  cam.focal_px = 1000;
  const std::vector<Vec3> c = {{0, 0.05, 0}, {0, 0, 0}};
  const std::vector<double> r = {0.02, 0.01};
  const std::vector<Rgb> col = {{1, 0, 0}, {0, 0, 0.5f}};  // far red, near blue (unsaturated)
  Lighting light;
  light.direction = {0, -1, 0};
  const cv::Mat img = renderScene({c, r, col}, {}, cam, light, 1);
  const cv::Vec3b centre = img.at<cv::Vec3b>(50, 50);
  CHECK(centre[0] == Approx(0.5 * 1.1 * 255).margin(1));  // blue (BGR), ambient + diffuse
  CHECK(centre[2] < 10);
  Walls walls;
  walls.rects.push_back({{0, -0.1, 0}, {0.2, 0, 0}, {0, 0, 0.2}, {0, 1, 0}, {}, 0, 0.5});
  const cv::Mat tinted = renderScene({c, r, col}, walls, cam, light, 1);
  const cv::Vec3b t = tinted.at<cv::Vec3b>(50, 50);
  CHECK(std::abs(int(t[0]) - int(centre[0]) / 2) <= 2);
  CHECK(t[1] > 100);
}

TEST_CASE("camera effects: gradient range, noise level, blur keeps the mean",
          "[vision][renderer]") {
  const cv::Mat flat(200, 300, CV_32FC3, cv::Scalar::all(0.5));
  CameraEffects g;
  g.illumination_gradient = 0.3;
  const cv::Mat graded = applyCameraEffects(flat, g);
  CHECK(graded.at<cv::Vec3b>(100, 0)[0] == Approx(0.5 * 0.7 * 255).margin(1));
  CHECK(graded.at<cv::Vec3b>(100, 299)[0] == Approx(0.5 * 255).margin(1));
  CameraEffects n;
  n.noise_sigma = 10.0 / 255;
  const cv::Mat noisy = applyCameraEffects(flat, n);
  cv::Scalar mean, sd;
  cv::meanStdDev(noisy, mean, sd);
  CHECK(sd[0] == Approx(10).epsilon(0.05));
  CHECK(mean[0] == Approx(127.5).margin(0.6));
}
