// The drop test, inclined plane and drum descriptions: the bundled files load; a missing or
// impossible field fails with the file, the line and the key (errors found only with the
// material, a shape it lacks or a drum mesh of other dimensions, name the key too).
#include <catch2/catch.hpp>
#include <functional>
#include <stdexcept>

#include "graintwin/sim/rigs/drop_test.h"
#include "graintwin/sim/rigs/drum_run.h"
#include "graintwin/sim/rigs/incline_test.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "rig_file_edit.h"

using namespace graintwin;
using namespace graintwin::sim::rigs;
using namespace graintwin::test;

namespace {

const std::string kRoot = GRAINTWIN_SOURCE_DIR;
const std::string kDrop = kRoot + "/datasets/rigs/drop-test.toml";
const std::string kIncline = kRoot + "/datasets/rigs/incline.toml";
const std::string kDrum = kRoot + "/datasets/rigs/drum-84mm.toml";
const std::string kDry = kRoot + "/datasets/materials/washed-coal-dry.toml";

using Loader = std::function<void(const std::string& rig)>;

void loadDrop(const std::string& rig) {
  loadRigInputs(rig, kDry, {}, readDropRig);
}
void loadIncline(const std::string& rig) {
  loadRigInputs(rig, kDry, {}, readInclineRig);
}
void loadDrum(const std::string& rig) {
  const auto in = loadRigInputs(rig, kDry, {}, readDrumRig);
  buildDrumScene(in.rig, in.material);
}

void checkCases(const std::string& bundled, const Loader& load,
                const std::vector<FieldErrorCase>& cases) {
  checkFieldErrors(bundled, "small-rig.toml", load, cases);
}

}  // namespace

TEST_CASE("the bundled drop, incline and drum rigs load", "[rigs][config]") {
  const auto drop = loadRigInputs(kDrop, kDry, {}, readDropRig);
  CHECK(rigType(kDrop) == "drop");
  CHECK(drop.rig.height == Approx(0.1));
  CHECK(drop.rig.orientations.size() == 3);
  CHECK(drop.rig.target_restitution == Approx(0.55));
  CHECK(pickedShape(drop.rig.particle, drop.material) == 0);  // "pair", with kind = spheres
  const auto incline = loadRigInputs(kIncline, kDry, {"particle.shape=triangle"}, readInclineRig);
  CHECK(rigType(kIncline) == "incline");
  CHECK(incline.rig.tilt_rate == Approx(2 * 3.141592653589793 / 180));
  CHECK(pickedShape(incline.rig.particle, incline.material) == 1);
  const auto drum = loadRigInputs(kDrum, kDry, {}, readDrumRig);
  CHECK(rigType(kDrum) == "drum");
  CHECK(drum.rig.diameter == Approx(0.084));
  CHECK(drum.rig.mesh_file.empty());
  const DrumScene scene = buildDrumScene(drum.rig, drum.material);
  CHECK(scene.walls.size() == 3);
  CHECK(scene.fill_count > 500);
  // The STL drum (datasets/meshes/drum-84mm.stl) matches the rig's dimensions.
  const auto mesh = loadRigInputs(kDrum, kDry, {"drum.wall=mesh"}, readDrumRig);
  const DrumScene with_mesh = buildDrumScene(mesh.rig, mesh.material);
  CHECK(with_mesh.mesh == 0);
  CHECK(with_mesh.walls.empty());
}

TEST_CASE("a drop test with a missing or impossible field fails with file, line and key",
          "[rigs][config]") {
  checkCases(kDrop, loadDrop,
             {
                 {"^height_mm = 100", "", "drop.height_mm", "[drop]"},
                 {"^start_gap_mm", "start_gap_mm = 200", "drop.start_gap_mm", "start_gap_mm"},
                 {"^plate = ", "plate = \"steel\"", "drop.plate", "plate"},
                 {"^measure = ", "measure = \"height\"", "drop.measure", "measure"},
                 {"^low = ", "low = 1.5", "search.low", "low"},
                 {"^high = ", "high = 0.01", "search.high", "high"},
                 {"^type = ", "type = \"drip\"", "rig.type", "type"},
                 {"^diameter_mm|^# diameter_mm", "diameter_mm = -5", "particle.diameter_mm",
                  "diameter_mm"},
                 {"^\\[drop\\]", "[drop]\ncolour = \"red\"", "drop.colour", "colour"},
             });
  // A shape the material does not have: found with the material, named at the rig's key.
  const std::string text = edited(kDrop, "^shape = ", "shape = \"cube\"");
  const std::string path = writeTemp("drop-shape.toml", text);
  const auto in = loadRigInputs(path, kDry, {}, readDropRig);
  const InputError e = inputErrorOf([&] { runDrops(in.rig, in.material, 0.5); });
  CHECK(e.location().key == "particle.shape");
  CHECK(e.location().line == lineOf(text, "shape"));
  CHECK(std::string(e.what()).find("pair, triangle") != std::string::npos);
}

TEST_CASE("orientations with a missing or impossible field fail with file, line and key",
          "[rigs][config]") {
  const std::string text = edited(kDrop, "^euler_zyx_deg", "euler_zyx_deg = [30, 60]");
  const std::string path = writeTemp("drop-euler.toml", text);
  {
    const InputError e = inputErrorOf([&] { loadDrop(path); });
    CHECK(e.location().file == path);
    CHECK(e.location().key.find("euler_zyx_deg") != std::string::npos);
    CHECK(e.location().line == lineOf(text, "euler_zyx_deg"));
  }
  const std::string both =
      edited(kDrop, "^angle_deg = 45", "angle_deg = 45\neuler_zyx_deg = [1, 2, 3]");
  CHECK_THROWS_AS(loadDrop(writeTemp("drop-both.toml", both)), InputError);
  const std::string zero = edited(kDrop, "^axis = \\[0, 1, 0\\]", "axis = [0, 0, 0]");
  CHECK_THROWS_AS(loadDrop(writeTemp("drop-zero.toml", zero)), InputError);
}

TEST_CASE("an incline with a missing or impossible field fails with file, line and key",
          "[rigs][config]") {
  checkCases(
      kIncline, loadIncline,
      {
          {"^rate_deg_s", "rate_deg_s = 0", "plane.rate_deg_s", "rate_deg_s"},
          {"^start_angle_deg", "start_angle_deg = 70", "plane.start_angle_deg", "start_angle_deg"},
          {"^max_angle_deg", "max_angle_deg = 95", "plane.max_angle_deg", "max_angle_deg"},
          {"^material = ", "material = \"glass\"", "plane.material", "material"},
          {"^slip_distance_mm", "slip_distance_mm = 0", "plane.slip_distance_mm",
           "slip_distance_mm"},
          {"^lock_rotation", "lock_rotation = 3", "particle.lock_rotation", "lock_rotation"},
          {"^name = ", "", "rig.name", "[rig]"},
      });
}

TEST_CASE("a drum with a missing or impossible field fails with file, line and key",
          "[rigs][config]") {
  checkCases(kDrum, loadDrum,
             {
                 {"^diameter_mm", "", "drum.diameter_mm", "[drum]"},
                 {"^rpm = ", "rpm = -5", "drum.rpm", "rpm"},
                 {"^fraction = ", "fraction = 0.9", "fill.fraction", "fraction"},
                 {"^wall = ", "wall = \"glass\"", "drum.wall", "wall"},
                 {"^sample_interval_s", "sample_interval_s = 5", "measure.sample_interval_s",
                  "sample_interval_s"},
                 {"^grid_mm", "grid_mm = 20", "measure.grid_mm", "grid_mm"},
                 {"^rpm = ", "rpm = 10\nspeed_rpm = 3", "drum.speed_rpm", "speed_rpm"},
             });
  // A mesh file that is not there.
  const std::string mesh =
      writeTemp("drum-mesh.toml", edited(kDrum, "^wall = ", "wall = \"mesh\""));
  const std::string text = edited(mesh, "^mesh_file", "mesh_file = \"none.stl\"");
  const std::string path = writeTemp("drum-none.toml", text);
  {
    const InputError e = inputErrorOf([&] { loadDrum(path); });
    CHECK(e.location().key == "drum.mesh_file");
    CHECK(e.location().line == lineOf(text, "mesh_file"));
  }
  // The STL is not a drum of these dimensions: found when the scene is built, named at the key.
  const auto in = loadRigInputs(kDrum, kDry, {"drum.wall=mesh", "drum.depth_mm=60"}, readDrumRig);
  {
    const InputError e = inputErrorOf([&] { buildDrumScene(in.rig, in.material); });
    CHECK(e.location().key == "drum.mesh_file");
  }
}
