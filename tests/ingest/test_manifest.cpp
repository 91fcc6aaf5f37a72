// The experiment manifest: the examples validate; each bad manifest names its key.
#include <catch2/catch.hpp>

#include <string>

#include "graintwin/core/error.h"
#include "graintwin/ingest/manifest.h"

using namespace graintwin;
using namespace graintwin::ingest;

namespace {

const std::string kHopper = R"(schema_version = 1
[experiment]
id = "h1"
date = "2026-03-01"
[rig]
type = "hopper"
[rig.hopper]
inner_diameter_mm = 150
opening_diameter_mm = 40
[rig.platform]
drop_height_mm = 200
[material]
name = "washed coal"
moisture_wb_percent = 7.5
[load_cell]
reading_unit = "mV"
calibration_factor = 2.5
calibration_unit = "N/mV"
[load_cell.repair]
duplicate_time = "average"
[files]
load_cell_csv = "cell.csv"
)";

InputError manifestError(const std::string& text) {
  try {
    parseManifest(text, "m.toml");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("expected an InputError for:\n" << text);
  throw;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("a hopper manifest converts to SI", "[manifest]") {
  const auto m = parseManifest(kHopper, "m.toml");
  CHECK(m.rig.type == RigType::hopper);
  CHECK(m.rig.drop_height == Approx(0.2));
  CHECK(m.rig.opening_diameter == Approx(0.04));
  CHECK(m.material.moisture_wb == Approx(0.075));
  CHECK(m.load_cell.calibration_factor == 2.5);
  CHECK(m.load_cell.csv.reading_unit == "mV");
  CHECK(m.load_cell.csv.repair.duplicate_time == DuplicateTimeRepair::average);
  CHECK(m.load_cell.csv.repair.backward_time == BackwardTimeRepair::error);
  REQUIRE(m.rig.parameters.size() == 3);
  CHECK(m.rig.parameters[2].key == "platform.drop_height_mm");
  CHECK(m.rig.parameters[2].value == 200);
  CHECK(m.text == kHopper);
}

TEST_CASE("the example manifests validate", "[manifest][examples]") {
  const std::string root = GRAINTWIN_SOURCE_DIR "/datasets/examples/";
  const auto hopper = readManifest(root + "hopper-synthetic/manifest.toml");
  CHECK(hopper.rig.type == RigType::hopper);
  CHECK(hopper.events.gate_open_time == 1.0);
  CHECK(hopper.load_cell.csv.dialect.decimal == ',');
  const auto slump = readManifest(root + "slump-synthetic/manifest.toml");
  CHECK(slump.rig.type == RigType::slump);
  CHECK(slump.rig.release == "swing_arm");
  CHECK(slump.rig.base_diameter == Approx(0.15));
  CHECK(slump.rig.tube_inner_diameter == Approx(0.06));
  // 150 mm over 300 px
  CHECK(slump.camera.scale.m_per_px == Approx(0.0005));
  CHECK(slump.camera.has_roi);
}

TEST_CASE("bad manifests name file, line and key", "[manifest][errors]") {
  auto e = manifestError(replaced(kHopper, "drop_height_mm = 200", "drop_height_mm = -5"));
  CHECK(e.location().file == "m.toml");
  CHECK(e.location().line == 11);
  CHECK(e.location().key == "rig.platform.drop_height_mm");
  CHECK_THAT(e.detail(), Catch::Contains("out of range"));

  e = manifestError(replaced(kHopper, "drop_height_mm = 200\n", ""));
  CHECK(e.location().key == "rig.platform.drop_height_mm");
  CHECK_THAT(e.detail(), Catch::Contains("required key is missing"));

  e = manifestError(
      replaced(kHopper, "drop_height_mm = 200", "drop_height_mm = 200\ndrop_hieght_mm = 3"));
  CHECK(e.location().key == "rig.platform.drop_hieght_mm");
  CHECK(e.location().line == 12);
  CHECK_THAT(e.detail(), Catch::Contains("unknown key"));

  e = manifestError(replaced(kHopper, "type = \"hopper\"", "type = \"silo\""));
  CHECK_THAT(e.detail(), Catch::Contains("expected one of 'hopper'"));

  e = manifestError(replaced(kHopper, "schema_version = 1", "schema_version = 3"));
  CHECK_THAT(e.detail(), Catch::Contains("manifest schema version 3 is not supported"));

  e = manifestError(replaced(kHopper, "\"N/mV\"", "\"furlong/mV\""));
  CHECK(e.location().key == "load_cell.calibration_unit");

  e = manifestError(replaced(kHopper, "reading_unit = \"mV\"", "reading_unit = \"ms\""));
  CHECK_THAT(e.detail(), Catch::Contains("'ms' is a time unit"));

  e = manifestError(replaced(kHopper, "\"average\"", "\"guess\""));
  CHECK(e.location().key == "load_cell.repair.duplicate_time");

  e = manifestError(replaced(kHopper, "opening_diameter_mm = 40", "opening_diameter_mm = 400"));
  CHECK_THAT(e.detail(), Catch::Contains("opening must be smaller"));

  e = manifestError(replaced(kHopper, "date = \"2026-03-01\"", "date = \"yesterday\""));
  CHECK(e.location().key == "experiment.date");

  e = manifestError(replaced(kHopper, "load_cell_csv = \"cell.csv\"", "frames = \"f_%d_%d.png\""));
  CHECK(e.location().key == "files.frames");

  e = manifestError(replaced(kHopper, "[rig]", "[rig\n"));
  CHECK_THAT(e.detail(), Catch::Contains("invalid TOML"));
  CHECK(e.location().line >= 5);
}

TEST_CASE("a hopper without a load cell is incomplete", "[manifest][errors]") {
  const auto e = manifestError(replaced(kHopper, "load_cell_csv = \"cell.csv\"", ""));
  CHECK_THAT(e.detail(), Catch::Contains("needs files.load_cell_csv"));
}

TEST_CASE("camera scale: direct or from two points, not both", "[manifest]") {
  const std::string camera = "[camera]\nfps = 100\nresolution_px = [200, 100]\n";
  auto m = parseManifest(kHopper + camera + "mm_per_px = 0.25\n", "m.toml");
  CHECK(m.camera.scale.m_per_px == Approx(0.25e-3));
  m = parseManifest(kHopper + camera +
                        "[camera.scale_reference]\nkind = \"points\"\nlength_mm = 50\n"
                        "points_px = [10, 10, 40, 50]\n",
                    "m.toml");
  CHECK(m.camera.scale.m_per_px == Approx(0.05 / 50.0));  // 3-4-5 triangle: 50 px
  auto e = manifestError(kHopper + camera);
  CHECK_THAT(e.detail(), Catch::Contains("give the pixel scale exactly once"));
  e = manifestError(kHopper + camera + "mm_per_px = 0.25\nroi_px = [150, 0, 100, 10]\n");
  CHECK_THAT(e.detail(), Catch::Contains("extends outside"));
  // Found by fuzz_ingest_manifest: a huge pixel count must be refused, not cast to int.
  e = manifestError(kHopper + camera + "mm_per_px = 0.25\nroi_px = [4e70, 0, 100, 10]\n");
  CHECK(e.location().key == "camera.roi_px");
  CHECK_THAT(e.detail(), Catch::Contains("expected at most 10000000 px"));
}

TEST_CASE("the camera keys vision reads are accepted and checked", "[manifest]") {
  const std::string camera =
      "[camera]\nfps = 100\nresolution_px = [200, 100]\nmodel = \"Mini AX\"\nexposure_us = 200\n"
      "base_row_px = 90\norigin_px = [100, 90]\n"
      "[camera.intrinsics]\nfx = 800\nfy = 800\ncx = 100\ncy = 50\ndistortion = [0, 0, 0, 0, 0]\n"
      "[camera.scale_reference]\nkind = \"checkerboard\"\ninner_corners = [7, 5]\nsquare_mm = 10\n"
      "image = \"calibration.png\"\n";
  const auto m = parseManifest(kHopper + camera, "m.toml");
  CHECK(m.camera.scale.reference == "checkerboard");
  CHECK(m.camera.scale.square_size == Approx(0.01));
  CHECK(m.camera.scale.inner_corners[0] == 7);
  CHECK(m.camera.intrinsics.fx == 800);
  CHECK(m.camera.exposure == Approx(200e-6));
  CHECK(*m.camera.base_row_px == 90);
  const auto e = manifestError(replaced(kHopper + camera, "base_row_px = 90", "base_row_px = 100"));
  CHECK(e.location().key == "camera.base_row_px");
  const auto p = parseManifest(
      kHopper + "[camera]\nfps = 100\nresolution_px = [200, 100]\npx_per_mm = 4\n", "m.toml");
  CHECK(p.camera.scale.m_per_px == Approx(0.25e-3));
}

TEST_CASE("a calibration factor whose force overflows is refused with its range",
          "[manifest][errors]") {
  const auto e =
      manifestError(replaced(kHopper, "calibration_factor = 2.5", "calibration_factor = 1e308"));
  CHECK(e.location().key == "load_cell.calibration_factor");
  CHECK(e.location().line == 17);
  CHECK_THAT(e.detail(), Catch::Contains("out of range") && Catch::Contains("1e+12"));
  // A negative factor (a bridge wired the other way round) stays allowed.
  CHECK(parseManifest(replaced(kHopper, "calibration_factor = 2.5", "calibration_factor = -2.5"),
                      "m.toml")
            .load_cell.calibration_factor == -2.5);
}

namespace {

const std::string kDrum = R"(schema_version = 1
[experiment]
id = "d1"
date = "2026-03-01"
[rig]
type = "drum"
[rig.drum]
diameter_mm = 84
depth_mm = 20
rotation_rpm = 15
[material]
name = "mcc"
[camera]
resolution_px = [406, 406]
mm_per_px = 0.2069
[files]
averaged_image = "drum.bmp"
)";

}  // namespace

TEST_CASE("a drum recording: one averaged image, no frame rate, the fill from the image",
          "[manifest][drum]") {
  const auto m = parseManifest(kDrum, "m.toml");
  CHECK(m.rig.type == RigType::rotating_drum);  // "drum" is the simulator's name
  CHECK(m.rig.drum_diameter == Approx(0.084));
  CHECK(m.rig.drum_depth == Approx(0.02));
  CHECK(m.rig.rotation_speed == Approx(15 * 2 * 3.14159265358979 / 60));
  CHECK(m.rig.fill_fraction == 0);  // not given: measured from the image
  CHECK(m.camera.fps == 0);
  CHECK(m.files.averaged_image == "drum.bmp");
  REQUIRE(m.rig.parameters.size() == 3);
  CHECK(m.rig.parameters[2].key == "drum.rotation_rpm");
  const auto filled = parseManifest(
      replaced(kDrum, "rotation_rpm = 15", "rotation_rpm = 15\nfill_fraction = 0.45"), "m.toml");
  CHECK(filled.rig.fill_fraction == Approx(0.45));
  const auto old_name = parseManifest(replaced(kDrum, "\"drum\"", "\"rotating_drum\""), "m.toml");
  CHECK(old_name.rig.type == RigType::rotating_drum);
}

TEST_CASE("a drum recording's bad keys are named", "[manifest][drum][errors]") {
  // Frames need the frame rate even with an averaged image.
  auto e = manifestError(replaced(kDrum, "averaged_image = \"drum.bmp\"",
                                  "averaged_image = \"drum.bmp\"\nframes = \"f_%03d.png\""));
  CHECK(e.location().key == "camera.fps");
  e = manifestError(
      replaced(kDrum, "[camera]\nresolution_px = [406, 406]\nmm_per_px = 0.2069\n", ""));
  CHECK(e.location().key == "camera");
  e = manifestError(replaced(kDrum, "rotation_rpm = 15", "rotation_rpm = 15\nfill_fraction = 1.2"));
  CHECK(e.location().key == "rig.drum.fill_fraction");
  e = manifestError(replaced(kDrum, "\"drum\"", "\"drums\""));
  CHECK(e.location().key == "rig.type");
}

TEST_CASE("the GranuDrum example manifests validate", "[manifest][examples][drum]") {
  const std::string root = GRAINTWIN_SOURCE_DIR "/datasets/examples/granudrum-mcc/";
  for (int rpm : {15, 45}) {
    const auto m = readManifest(root + std::to_string(rpm) + "rpm/manifest.toml");
    CHECK(m.rig.type == RigType::rotating_drum);
    CHECK(m.rig.rotation_speed == Approx(rpm * 2 * 3.14159265358979 / 60));
    CHECK(m.files.averaged_image == "../gd_nature_" + std::to_string(rpm) + "rpm_averaged.bmp");
    CHECK(m.camera.scale.m_per_px == Approx(0.2069e-3));
  }
}
