// Scale from a checkerboard (issue: within 0.5 %), an ArUco marker and a reference object.
#include <catch2/catch.hpp>

#include <cmath>

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "graintwin/vision/render_effects.h"
#include "graintwin/vision/renderer.h"
#include "graintwin/vision/scale_targets.h"

using namespace graintwin;
using namespace graintwin::vision;

namespace {

RenderCamera frontCamera(double distance, double focal) {
  RenderCamera cam;
  cam.width = 640;
  cam.height = 480;
  cam.position = {0, -distance, 0};
  cam.look_at = {0, 0, 0};
  cam.focal_px = focal;
  return cam;
}

// A 10 x 7 checkerboard of 10 mm squares (9 x 6 inner corners) at the origin, turned by `yaw`
// about the vertical axis.
WallRect board(double yaw) {
  WallRect b;
  b.centre = {0, 0, 0};
  b.half_u = {0.05 * std::cos(yaw), 0.05 * std::sin(yaw), 0};
  b.half_v = {0, 0, 0.035};
  b.colour = {0.85f, 0.85f, 0.85f};
  b.colour2 = {0.05f, 0.05f, 0.05f};
  b.checker_size = 0.010;
  return b;
}

cv::Mat renderBoard(const RenderCamera& cam, double yaw, const CameraEffects& fx) {
  Walls walls;
  walls.rects.push_back(board(yaw));
  Lighting light;
  light.direction = {0, -1, 0};
  light.ambient = 0.3;
  light.diffuse = 0.7;
  light.background = {0.95f, 0.95f, 0.95f};
  return applyCameraEffects(renderSceneLinear({}, walls, cam, light, 3), fx);
}

}  // namespace

TEST_CASE("checkerboard scale within 0.5 % (noise and blur)", "[vision][scale]") {
  const RenderCamera cam = frontCamera(0.5, 2000);  // 4000 px/m at the board
  CameraEffects fx;
  fx.noise_sigma = 8.0 / 255;
  fx.blur_sigma = 1.0;
  const cv::Mat img = renderBoard(cam, 0, fx);
  const PlaneMapping m = mappingFromCheckerboard(img, {9, 6}, 0.010);
  const double scale = m.pxPerMetreAt(cam.project({0, 0, 0}));
  std::printf("checkerboard scale %.2f px/m (true %.2f), error %.3f %%\n", scale,
              cam.pxPerMetreAtTarget(), 100 * (scale / cam.pxPerMetreAtTarget() - 1));
  CHECK(std::abs(scale / cam.pxPerMetreAtTarget() - 1) < 0.005);
  // Orientation: X to the right, Y up.
  const cv::Point2d d = m.toPlane({330, 230}) - m.toPlane({310, 250});
  CHECK(d.x > 0);
  CHECK(d.y > 0);
}

TEST_CASE("checkerboard homography corrects a perspective (turned) view within 0.5 %",
          "[vision][scale]") {
  const double yaw = 30 * units::deg;
  const RenderCamera cam = frontCamera(0.45, 2000);
  const cv::Mat img = renderBoard(cam, yaw, {});
  const PlaneMapping m = mappingFromCheckerboard(img, {9, 6}, 0.010);
  // Two points of the board 80 mm apart along it, and 60 mm apart vertically.
  const WallRect b = board(yaw);
  const Vec3 u = b.half_u / norm(b.half_u);
  const Vec3 p0 = b.centre - u * 0.04, p1 = b.centre + u * 0.04, p2 = b.centre + Vec3{0, 0, 0.03},
             p3 = b.centre - Vec3{0, 0, 0.03};
  const double along = cv::norm(m.toPlane(cam.project(p1)) - m.toPlane(cam.project(p0)));
  const double up = cv::norm(m.toPlane(cam.project(p2)) - m.toPlane(cam.project(p3)));
  std::printf("turned checkerboard: 80 mm measures %.3f mm, 60 mm measures %.3f mm\n",
              along / units::mm, up / units::mm);
  CHECK(along == Approx(0.080).epsilon(0.005));
  CHECK(up == Approx(0.060).epsilon(0.005));
  // A single scale (no perspective correction) would be off by far more than 0.5 % here.
  const double near_scale = m.pxPerMetreAt(cam.project(p0)),
               far_scale = m.pxPerMetreAt(cam.project(p1));
  CHECK(std::abs(near_scale / far_scale - 1) > 0.05);
}

TEST_CASE("ArUco marker scale within 0.5 %", "[vision][scale]") {
  auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Mat marker;
  cv::aruco::drawMarker(dict, 7, 200, marker, 1);
  cv::Mat canvas(480, 640, CV_8U, cv::Scalar(255));
  marker.copyTo(canvas(cv::Rect(220, 140, 200, 200)));
  // Turn by 12 deg about the marker centre (side lengths unchanged), blur, noise.
  const cv::Mat rot = cv::getRotationMatrix2D({319.5, 239.5}, 12, 1.0);
  cv::warpAffine(canvas, canvas, rot, canvas.size(), cv::INTER_CUBIC, cv::BORDER_CONSTANT, 255);
  cv::GaussianBlur(canvas, canvas, {0, 0}, 1.0);
  cv::Mat noise(canvas.size(), CV_16S);
  cv::randn(noise, 0, 6);
  cv::Mat noisy;
  canvas.convertTo(noisy, CV_16S);
  noisy += noise;
  noisy.convertTo(canvas, CV_8U);
  const double scale = scaleFromAruco(canvas, "DICT_4X4_50", 0.050);  // 200 px per 50 mm
  std::printf("ArUco scale %.2f px/m (true 4000), error %.3f %%\n", scale,
              100 * (scale / 4000 - 1));
  CHECK(std::abs(scale / 4000 - 1) < 0.005);
  REQUIRE_THROWS_WITH(scaleFromAruco(canvas, "DICT_9X9", 0.05), Catch::Contains("unknown ArUco"));
  REQUIRE_THROWS_WITH(
      scaleFromAruco(cv::Mat(100, 100, CV_8U, cv::Scalar(255)), "DICT_4X4_50", 0.05),
      Catch::Contains("no ArUco marker"));
}

TEST_CASE("scale from the base pipe's outer diameter within 0.5 %", "[vision][scale]") {
  const RenderCamera cam = frontCamera(1.0, 2400);  // 2400 px/m at the pipe axis
  Walls walls;
  WallCylinder pipe;
  pipe.base = {0, 0, -0.06};
  pipe.axis = {0, 0, 1};
  pipe.radius = 0.075;
  pipe.length = 0.12;
  pipe.colour = {0.3f, 0.32f, 0.35f};
  walls.cylinders.push_back(pipe);
  Lighting light;
  CameraEffects fx;
  fx.noise_sigma = 5.0 / 255;
  fx.blur_sigma = 1.0;
  const cv::Mat img = applyCameraEffects(renderSceneLinear({}, walls, cam, light, 2), fx);
  const double scale = scaleFromReferenceWidth(img, {0, 220, 640, 40}, 0.150);
  std::printf("reference-width scale %.2f px/m (true 2400), error %.3f %%\n", scale,
              100 * (scale / 2400 - 1));
  CHECK(std::abs(scale / 2400 - 1) < 0.005);
  REQUIRE_THROWS_WITH(scaleFromReferenceWidth(img, {0, 20, 640, 10}, 0.150),
                      Catch::Contains("no reference object"));
}

TEST_CASE("no scale given or found is an InputError", "[vision][scale]") {
  CameraModel cam;
  REQUIRE_THROWS_AS(resolveScale(cam, cv::Mat(10, 10, CV_8UC3)), InputError);
  REQUIRE_THROWS_WITH(resolveScale(cam, cv::Mat(10, 10, CV_8UC3)), Catch::Contains("no scale"));
  cam.scale_target.kind = ScaleTarget::Kind::checkerboard;
  cam.scale_target.inner_corners = {9, 6};
  cam.scale_target.square_size = 0.01;
  REQUIRE_THROWS_WITH(resolveScale(cam, cv::Mat(200, 200, CV_8UC3, cv::Scalar::all(128))),
                      Catch::Contains("no checkerboard"));
}
