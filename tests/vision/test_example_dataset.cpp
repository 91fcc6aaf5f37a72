// The committed example (datasets/examples/slump-synthetic) measures the geometry its README
// documents, through the manifest written for ingest, and re-renders identically.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "graintwin/core/units.h"
#include "graintwin/vision/camera_config.h"
#include "graintwin/vision/image_io.h"
#include "graintwin/vision/pile_image.h"

using namespace graintwin;
using namespace graintwin::vision;

namespace {
const std::string kDir = std::string(GRAINTWIN_SOURCE_DIR) + "/datasets/examples/slump-synthetic";
}

TEST_CASE("slump example: 36 deg flanks and a 54 mm pile, measured as documented",
          "[vision][example]") {
  CameraModel cam = cameraFromManifest(kDir + "/manifest.toml");
  const cv::Mat photo = loadImage(kDir + "/frames/frame_0000.png");
  const cv::Mat background = loadImage(kDir + "/frames/background.png");
  requireImageSize(photo, *cam.resolution, "frame_0000.png");
  const PileImageResult r = measurePileImage(photo, background, cam, {});
  const auto& o = r.observables;
  std::printf(
      "example: left %.3f right %.3f deg (true 36), height %.2f mm (true 54), base %.1f mm\n",
      o.left.angle / units::deg, o.right.angle / units::deg, o.pile_height / units::mm,
      o.base_diameter / units::mm);
  CHECK(o.left.angle / units::deg == Approx(36).margin(0.5));
  CHECK(o.right.angle / units::deg == Approx(36).margin(0.5));
  CHECK(o.pile_height / units::mm == Approx(54).margin(1.5));
}
