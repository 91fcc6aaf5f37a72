// The render camera derived from a manifest's camera puts the world origin (pile axis on the
// base) on origin_px and has the manifest's scale in the plane of the axis, for the pinhole and
// the orthographic case.
#include <catch2/catch.hpp>

#include "graintwin/core/config.h"
#include "graintwin/core/error.h"
#include "graintwin/ingest/manifest.h"
#include "graintwin/twin/render_view.h"
#include "graintwin/vision/camera_config.h"
#include "manifest_text.h"

using namespace graintwin;

namespace {

struct Cam {
  vision::CameraModel model;
  ingest::CameraInfo info;
};

Cam camera(const std::string& extra) {
  const std::string text = slumpManifestText(
      "[rig.tube]\ninner_diameter_mm = 40\n[rig.fill]\nheight_mm = 80\n[rig.release]\n"
      "type = \"swing_arm\"\n[rig.base]\ndiameter_mm = 100\n",
      "[camera]\nfps = 10\nresolution_px = [400, 300]\nmm_per_px = 0.5\n" + extra);
  const auto m = ingest::parseManifest(text, "m.toml");
  const ConfigTable root = ConfigTable::fromString(text, "m.toml");
  return {vision::cameraFromConfig(root.table("camera")), m.camera};
}

}  // namespace

TEST_CASE("pinhole render camera from scale, origin and intrinsics", "[twin][render]") {
  const Cam c = camera(
      "origin_px = [210, 250]\n[camera.intrinsics]\nfx = 2000\nfy = 2000\n"
      "cx = 199.5\ncy = 149.5\n");
  const auto rc = twin::renderCameraFor(c.model, c.info, "m.toml");
  CHECK_FALSE(rc.orthographic);
  const cv::Point2d o = rc.project({0, 0, 0});
  CHECK(o.x == Approx(210).margin(1e-9));
  CHECK(o.y == Approx(250).margin(1e-9));
  // 20 mm right and 30 mm up in the plane y = 0: 40 and 60 px at 0.5 mm/px.
  const cv::Point2d p = rc.project({0.020, 0, 0.030});
  CHECK(p.x == Approx(250).margin(1e-9));
  CHECK(p.y == Approx(190).margin(1e-9));
  // Distance = f / scale = 2000 px / 2000 px/m = 1 m.
  CHECK(rc.position.y == Approx(-1.0));
}

TEST_CASE("orthographic render camera without intrinsics; origin required", "[twin][render]") {
  const Cam c = camera("origin_px = [100, 280]\n");
  const auto rc = twin::renderCameraFor(c.model, c.info, "m.toml");
  CHECK(rc.orthographic);
  const cv::Point2d p = rc.project({-0.010, 0.5, 0.005});  // depth does not matter
  CHECK(p.x == Approx(80).margin(1e-9));
  CHECK(p.y == Approx(270).margin(1e-9));
  const Cam none = camera("");
  CHECK_THROWS_WITH(twin::renderCameraFor(none.model, none.info, "m.toml"),
                    Catch::Contains("origin_px"));
}
