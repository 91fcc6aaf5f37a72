// Plausibility warnings of rig dimensions against each other and the particle size
// (rig_plausibility.h): none for the bundled rigs; one naming the key, its value and the bound for
// each implausible value (a unit slip); warnings only, the inputs still load.
#include <catch2/catch.hpp>

#include "graintwin/sim/rigs/drop_rig.h"
#include "graintwin/sim/rigs/drum_rig.h"
#include "graintwin/sim/rigs/hopper_rig.h"
#include "graintwin/sim/rigs/incline_rig.h"
#include "graintwin/sim/rigs/rig_file.h"

using namespace graintwin;
using namespace graintwin::sim::rigs;

namespace {

const std::string kRoot = GRAINTWIN_SOURCE_DIR;
const std::string kDry = kRoot + "/datasets/materials/washed-coal-dry.toml";

std::string rig(const std::string& name) {
  return kRoot + "/datasets/rigs/" + name + ".toml";
}

std::vector<std::string> slumpWarnings(const std::vector<std::string>& overrides) {
  return loadSlumpInputs(rig("slump-small"), kDry, overrides).warnings;
}

std::vector<std::string> hopperWarnings(const std::vector<std::string>& overrides) {
  return loadRigInputs(rig("hopper-small"), kDry, overrides, readHopperRig).sources.warnings;
}

}  // namespace

TEST_CASE("the bundled rigs with the bundled materials are plausible", "[rigs][plausibility]") {
  for (const char* m : {"washed-coal-dry", "washed-coal-7.5wb", "washed-coal-15wb"}) {
    const std::string material = kRoot + "/datasets/materials/" + m + ".toml";
    INFO(m);
    for (const char* s : {"slump-small", "slump-60mm", "slump-100mm"})
      CHECK(loadSlumpInputs(rig(s), material).warnings.empty());
    for (const char* h : {"hopper-small", "hopper-40mm"})
      CHECK(loadRigInputs(rig(h), material, {}, readHopperRig).sources.warnings.empty());
    CHECK(loadRigInputs(rig("drum-84mm"), material, {}, readDrumRig).sources.warnings.empty());
    CHECK(loadRigInputs(rig("drop-test"), material, {}, readDropRig).sources.warnings.empty());
    CHECK(loadRigInputs(rig("incline"), material, {}, readInclineRig).sources.warnings.empty());
  }
}

TEST_CASE("implausible rig dimensions are warned about, naming key, value and bound",
          "[rigs][plausibility]") {
  // washed-coal-dry: 0.625 mm mean radius x size_scale 4 = 5 mm mean diameter.
  const auto drop = hopperWarnings({"platform.drop_height_mm=0.2"});
  REQUIRE(drop.size() == 1);
  CHECK(drop[0] ==
        "platform.drop_height_mm = 0.2 mm is below one particle diameter (mean 5 mm): "
        "implausible for this rig, a unit error? (plausibility check; the run goes on)");
  // At the bound no warning: 5 mm is one diameter.
  CHECK(hopperWarnings({"platform.drop_height_mm=5"}).empty());
  CHECK(hopperWarnings({"platform.drop_height_mm=4.9"}).size() == 1);

  const auto fill = slumpWarnings({"fill.height_mm=0.1"});
  REQUIRE(fill.size() == 1);
  CHECK(fill[0].rfind("fill.height_mm = 0.1 mm is below 2 particle diameters (10 mm; mean "
                      "diameter 5 mm)",
                      0) == 0);
  const auto tube = slumpWarnings({"tube.inner_diameter_mm=19"});
  REQUIRE(tube.size() == 1);
  CHECK(tube[0].rfind("tube.inner_diameter_mm = 19 mm is below 4 particle diameters (20 mm;", 0) ==
        0);
  CHECK(slumpWarnings({"tube.inner_diameter_mm=20"}).empty());

  const auto opening = hopperWarnings({"hopper.opening_diameter_mm=15"});
  REQUIRE(opening.size() == 1);
  CHECK(opening[0].rfind("hopper.opening_diameter_mm = 15 mm is below 4 particle diameters", 0) ==
        0);
}

TEST_CASE("an implausible particle size is warned about for every rig", "[rigs][plausibility]") {
  // size_scale 10000 instead of 4: 12.5 m grains (the measured mean radius 0.625 mm scaled),
  // beyond the tube and the fill too.
  const auto giant = slumpWarnings({"particles.size_scale=10000"});
  REQUIRE(giant.size() == 3);
  CHECK(giant[0].rfind("mean particle diameter 1.25e+04 mm (after particles.size_scale) is "
                       "outside the 0.01 mm to 100 mm of bench-test grains",
                       0) == 0);
  CHECK(giant[1].rfind("tube.inner_diameter_mm", 0) == 0);
  CHECK(giant[2].rfind("fill.height_mm", 0) == 0);
  const auto tiny =
      loadRigInputs(rig("drop-test"), kDry, {"particles.size_scale=0.001"}, readDropRig)
          .sources.warnings;
  REQUIRE(tiny.size() == 1);
  CHECK(tiny[0].rfind("mean particle diameter 0.00125 mm", 0) == 0);
}
