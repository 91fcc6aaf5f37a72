// The manifest's [camera] table: keys, units, and located errors.
#include <catch2/catch.hpp>

#include "graintwin/core/config.h"
#include "graintwin/core/units.h"
#include "graintwin/vision/camera_config.h"

using namespace graintwin;
using namespace graintwin::vision;

namespace {
CameraModel parse(const std::string& toml) {
  const ConfigTable root = ConfigTable::fromString(toml, "manifest.toml");
  return cameraFromConfig(root.table("camera"));
}
}  // namespace

TEST_CASE("camera table: scale, resolution, roi, base row and intrinsics", "[vision][config]") {
  const CameraModel c = parse(R"(
[rig]
type = "slump"
[camera]
fps = 500
resolution_px = [1920, 1080]
mm_per_px = 0.25
roi_px = [100, 50, 1600, 900]
base_row_px = 812.5
[camera.intrinsics]
fx = 2000
fy = 2010
cx = 960
cy = 540
distortion = [-0.1, 0.01, 0, 0, 0]
)");
  CHECK(c.fps == 500);
  REQUIRE(c.resolution);
  CHECK(*c.resolution == cv::Size(1920, 1080));
  REQUIRE(c.roi);
  CHECK(*c.roi == cv::Rect(100, 50, 1600, 900));
  CHECK(*c.base_row == 812.5);
  REQUIRE(c.mapping.valid());
  CHECK(c.mapping.pxPerMetreAt({500, 500}) == Approx(4000));
  // 4 px to the right is 1 mm; rows grow downwards, Y up.
  const cv::Point2d d = c.mapping.toPlane({104, 100}) - c.mapping.toPlane({100, 104});
  CHECK(d.x == Approx(1e-3));
  CHECK(d.y == Approx(1e-3));
  REQUIRE(c.intrinsics);
  CHECK(c.intrinsics->camera_matrix(1, 1) == 2010);
  CHECK(c.intrinsics->distortion.size() == 5);
}

TEST_CASE("camera table: px_per_mm and scale references", "[vision][config]") {
  CHECK(parse("[camera]\npx_per_mm = 8\n").mapping.pxPerMetreAt({0, 0}) == Approx(8000));
  // ingest's two-point reference: 300 px for 150 mm.
  const CameraModel p = parse(
      "[camera]\n[camera.scale_reference]\nkind = \"points\"\nlength_mm = 150\n"
      "points_px = [170, 420, 470, 420]\n");
  CHECK(p.mapping.pxPerMetreAt({0, 0}) == Approx(2000));
  const CameraModel c = parse(
      "[camera]\n[camera.scale_reference]\nkind = \"checkerboard\"\ninner_corners = [9, 6]\n"
      "square_mm = 12.5\n");
  CHECK_FALSE(c.mapping.valid());
  CHECK(c.scale_target.kind == ScaleTarget::Kind::checkerboard);
  CHECK(c.scale_target.inner_corners == cv::Size(9, 6));
  CHECK(c.scale_target.square_size == Approx(0.0125));
  const CameraModel a =
      parse("[camera]\n[camera.scale_reference]\nkind = \"aruco\"\nlength_mm = 40\n");
  CHECK(a.scale_target.kind == ScaleTarget::Kind::aruco);
  CHECK(a.scale_target.marker_size == Approx(0.040));
  const CameraModel r = parse(
      "[camera]\n[camera.scale_reference]\nkind = \"reference_width\"\nlength_mm = 160\n"
      "band_px = [0, 900, 1920, 40]\n");
  CHECK(r.scale_target.reference_width == Approx(0.160));
  CHECK(r.scale_target.reference_band == cv::Rect(0, 900, 1920, 40));
}

TEST_CASE("the slump example's manifest (written for ingest) reads", "[vision][config]") {
  const CameraModel c = cameraFromManifest(std::string(GRAINTWIN_SOURCE_DIR) +
                                           "/datasets/examples/slump-synthetic/manifest.toml");
  CHECK(c.fps > 0);
  CHECK(c.resolution.has_value());
  CHECK(c.mapping.valid());
}

TEST_CASE("camera table errors are located and explain themselves", "[vision][config]") {
  REQUIRE_THROWS_WITH(parse("[camera]\npx_per_mm = 4\nmm_per_px = 0.25\n"),
                      Catch::Contains("not both"));
  REQUIRE_THROWS_WITH(parse("[camera]\nmm_per_pix = 0.25\n"),
                      Catch::Contains("unknown key") && Catch::Contains("mm_per_px") &&
                          Catch::Contains("manifest.toml:2"));
  REQUIRE_THROWS_WITH(parse("[camera]\nmm_per_px = -1\n"), Catch::Contains("camera.mm_per_px"));
  REQUIRE_THROWS_WITH(parse("[camera]\nresolution_px = [1920]\n"), Catch::Contains("expected 2"));
  REQUIRE_THROWS_WITH(parse("[camera]\nresolution_px = [640, 480]\nroi_px = [0, 0, 700, 100]\n"),
                      Catch::Contains("beyond"));
  REQUIRE_THROWS_WITH(parse("[camera]\n[camera.scale_reference]\nkind = \"ruler\"\n"),
                      Catch::Contains("checkerboard"));
  REQUIRE_THROWS_WITH(
      parse("[camera]\nmm_per_px = 0.5\n[camera.scale_reference]\nkind = \"aruco\"\n"
            "length_mm = 40\n"),
      Catch::Contains("once"));
  REQUIRE_THROWS_AS(parse("[camera]\n[camera.intrinsics]\nfx = 1\n"), InputError);
}

TEST_CASE("camera table: base_row_px must be a row of the image when the resolution is known",
          "[vision][config]") {
  const std::string camera = "[camera]\nresolution_px = [640, 480]\nmm_per_px = 0.25\n";
  CHECK(*parse(camera + "base_row_px = 479.5\n").base_row == 479.5);
  CHECK(*parse(camera + "base_row_px = 0\n").base_row == 0);
  for (const char* row : {"480", "1e9"})
    REQUIRE_THROWS_WITH(parse(camera + "base_row_px = " + row + "\n"),
                        Catch::Contains("camera.base_row_px") &&
                            Catch::Contains("a row of the 640 x 480 px image") &&
                            Catch::Contains("[0, 480)") && Catch::Contains("manifest.toml:4"));
  REQUIRE_THROWS_WITH(parse(camera + "base_row_px = nan\n"), Catch::Contains("camera.base_row_px"));
  REQUIRE_THROWS_WITH(parse(camera + "base_row_px = -1\n"), Catch::Contains("camera.base_row_px"));
  // Without a resolution the image decides (vision's --base-row check, the measurement).
  CHECK(*parse("[camera]\nbase_row_px = 5000\n").base_row == 5000);
}
