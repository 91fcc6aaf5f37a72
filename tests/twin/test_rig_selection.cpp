// The manifest's rig values become overrides of the chosen rig description, and the
// description is chosen in the documented order (docs/twin.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "graintwin/core/error.h"
#include "graintwin/ingest/manifest.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/twin/rig_selection.h"
#include "manifest_text.h"

using namespace graintwin;
namespace fs = std::filesystem;

namespace {

const std::string kRigs = std::string(GRAINTWIN_SOURCE_DIR) + "/datasets/rigs";
const std::string kMaterial =
    std::string(GRAINTWIN_SOURCE_DIR) + "/datasets/materials/washed-coal-dry.toml";

ingest::ExperimentManifest manifest(const std::string& rig_name, double tube_mm, double fill_mm) {
  const std::string text = slumpManifestText(
      "name = \"" + rig_name + "\"\n[rig.tube]\ninner_diameter_mm = " + std::to_string(tube_mm) +
      "\n[rig.fill]\nheight_mm = " + std::to_string(fill_mm) +
      "\n[rig.release]\ntype = \"lift\"\nlift_speed_mm_s = 50\n"
      "[rig.base]\ntype = \"plate\"\ndiameter_mm = 150\n");
  return ingest::parseManifest(text, "manifest.toml");
}

}  // namespace

TEST_CASE("manifest rig values override the rig description", "[twin][rig]") {
  const auto m = manifest("slump-60mm", 55, 120);
  const auto s = twin::selectRig(m, "", "", kRigs);
  CHECK(s.rig_file == kRigs + "/slump-60mm.toml");
  const auto in = sim::rigs::loadSlumpInputs(s.rig_file, kMaterial, s.overrides);
  CHECK(in.rig.tube_inner_diameter == Approx(0.055));
  CHECK(in.rig.fill_height == Approx(0.120));
  CHECK(in.rig.base_diameter == Approx(0.150));
  CHECK(in.rig.release == sim::rigs::ReleaseKind::lift);
  CHECK(in.rig.lift_speed == Approx(0.05));
  CHECK(in.rig.base == sim::rigs::BaseKind::plate);
  // Simulation-only settings stay the description's.
  CHECK(in.rig.tube_length == Approx(0.2));
}

TEST_CASE("rig description: --rig, then rig.toml in the folder, then rig.name, then type",
          "[twin][rig]") {
  const fs::path dir = fs::temp_directory_path() / "graintwin-twin-rigsel";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto m = manifest("no-such-rig", 60, 150);
  CHECK(twin::selectRig(m, dir.string(), "", kRigs).rig_file == kRigs + "/slump-60mm.toml");
  fs::copy_file(kRigs + "/slump-small.toml", dir / "rig.toml");
  CHECK(twin::selectRig(m, dir.string(), "", kRigs).rig_file == (dir / "rig.toml").string());
  CHECK(twin::selectRig(m, dir.string(), kRigs + "/slump-100mm.toml", kRigs).rig_file ==
        kRigs + "/slump-100mm.toml");
  CHECK(twin::selectRig(manifest("slump-100mm", 60, 90), "", "", kRigs).rig_file ==
        kRigs + "/slump-100mm.toml");
  CHECK_THROWS_AS(twin::selectRig(m, "", "", dir.string()), InputError);  // no default there
  fs::remove_all(dir);
}
