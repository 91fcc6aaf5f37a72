// graintwin sim RIG --material MATERIAL end to end: a small slump from the bundled files with
// --set overrides writes the observables.md keys into summary.json and result.h5; a bad rig
// value exits 2 naming file, line and key.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "rig_file_edit.h"

using graintwin::test::readText;
using graintwin::test::runGraintwin;

namespace {

const std::string kRoot = GRAINTWIN_SOURCE_DIR;

std::string scratch(const std::string& name) {
  const std::string dir = "/tmp/graintwin-test-rigs-cli-" + std::to_string(::getpid()) + "-" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

const std::string kSmall =
    " --set tube.inner_diameter_mm=30 --set tube.length_mm=80 --set fill_height_mm=45"
    " --set fill.pour_region_height_mm=25 --set base.diameter_mm=90 --set "
    "base.catch_diameter_mm=200"
    " --set release.pivot_height_mm=200 --set run.time_limit_s=1 --set run.snapshot_interval_s=0"
    " --set fill.pour_rate_per_s=2000 --threads 1 --no-vtk";

}  // namespace

TEST_CASE("graintwin sim RIG --material runs a slump and reports the observables", "[rigs][cli]") {
  const std::string dir = scratch("ok");
  const int rc =
      runGraintwin("sim '" + kRoot + "/datasets/rigs/slump-60mm.toml' --material '" + kRoot +
                       "/datasets/materials/washed-coal-dry.toml' --set mu_r=0.2" + kSmall +
                       " -o '" + dir + "/out'",
                   dir + "/log.txt");
  const std::string log = readText(dir + "/log.txt");
  INFO(log);
  REQUIRE(rc == 0);
  for (const char* f : {"result.h5", "walls.csv", "summary.json"})
    CHECK(std::filesystem::exists(dir + "/out/" + f));
  const auto j = nlohmann::json::parse(readText(dir + "/out/summary.json"));
  for (const char* key :
       {"bulk_density_kg_m3", "pile_height_mm", "base_diameter_mm", "angle_left_deg",
        "angle_right_deg", "angle_of_repose_deg", "angle_fit_stderr_deg", "profile",
        "profile_radial", "column_failed", "fill_height_mm", "release_time_s"})
    CHECK(j.contains(key));
  CHECK(j["completed"] == true);
  CHECK(j["kind"] == "rig_simulation");
  CHECK(j["column_failed"] == true);
  CHECK(j["angle_of_repose_deg"].get<double>() > 10);
  CHECK(j["profile"]["x_mm"].size() == j["profile"]["h_mm"].size());
  CHECK(j["overrides"].size() == 11);
  CHECK_THAT(log, Catch::Contains("angle_of_repose_deg = "));
  // No scratch files left behind.
  CHECK_FALSE(std::filesystem::exists(dir + "/out/.fill.checkpoint"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out/.result-rig.h5"));
}

TEST_CASE("graintwin sim RIG --material exits 2 on a bad --set rig value, naming it and the file",
          "[rigs][cli]") {
  const std::string dir = scratch("bad");
  const std::string rig = kRoot + "/datasets/rigs/slump-60mm.toml";
  const int rc = runGraintwin(
      "sim '" + rig + "' --material '" + kRoot +
          "/datasets/materials/washed-coal-dry.toml' --set fill_height_mm=500 -o '" + dir + "/out'",
      dir + "/log.txt");
  CHECK(rc == 2);
  const std::string log = readText(dir + "/log.txt");
  // The value is the --set argument's (the short name as the key it stands for), not a line's.
  CHECK_THAT(log, Catch::Contains("error: --set fill.height_mm=500 (overriding " + rig +
                                  "): 'fill.height_mm': the fill must be below the tube's top"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out/summary.json"));
}

TEST_CASE("graintwin sim runs the drop test, incline and drum rigs; cor-search finds the CoR",
          "[rigs][cli]") {
  const std::string dir = scratch("small");
  const std::string material =
      " --material '" + kRoot + "/datasets/materials/washed-coal-dry.toml'";
  const auto rig = [](const char* name) { return " '" + kRoot + "/datasets/rigs/" + name + "'"; };
  struct Run {
    std::string args;
    const char* out;
    std::vector<const char*> keys;  // observables.md keys in summary.json
  };
  const std::vector<Run> runs = {
      {"sim" + rig("drop-test.toml") + material + " --set particle.shape=sphere",
       "drop",
       {"restitution"}},
      {"sim" + rig("incline.toml") + material + " --set plane.start_angle_deg=20",
       "incline",
       {"slip_angle_deg"}},
      {"sim" + rig("drum-84mm.toml") + material +
           " --set particles.size_scale=7 --set fill.fraction=0.3 --set rpm=30"
           " --set fill.settle_time_s=0.1 --set measure.settle_time_s=0.2"
           " --set measure.window_s=0.2 --set measure.sample_interval_s=0.05",
       "drum",
       {"dynamic_angle_deg", "free_surface"}},
      {"cor-search" + rig("drop-test.toml") + material +
           " --set particle.shape=sphere --target 0.6",
       "cor",
       {"input_restitution", "restitution"}},
  };
  for (const Run& r : runs) {
    const int rc = runGraintwin(r.args + " --threads 1 --no-vtk -o '" + dir + "/" + r.out + "'",
                                dir + "/log.txt");
    const std::string log = readText(dir + "/log.txt");
    INFO(r.args << "\n" << log);
    REQUIRE(rc == 0);
    CHECK(std::filesystem::exists(dir + "/" + r.out + "/result.h5"));
    const auto j = nlohmann::json::parse(readText(dir + "/" + r.out + "/summary.json"));
    for (const char* key : r.keys) CHECK(j.contains(key));
    CHECK(log.find(r.keys[0]) != std::string::npos);  // the printed summary
  }
  const auto drop = nlohmann::json::parse(readText(dir + "/drop/summary.json"));
  CHECK(drop["restitution"].get<double>() == Approx(0.55).epsilon(0.01));  // a sphere: the input
  const auto cor = nlohmann::json::parse(readText(dir + "/cor/summary.json"));
  CHECK(cor["input_restitution"].get<double>() == Approx(0.6).epsilon(0.01));
  const auto incline = nlohmann::json::parse(readText(dir + "/incline/summary.json"));
  CHECK(incline["slip_angle_deg"].get<double>() == Approx(23.27).margin(1.0));  // atan(0.43)
  const auto drum = nlohmann::json::parse(readText(dir + "/drum/summary.json"));
  CHECK(drum["dynamic_angle_deg"].get<double>() > 5);
  CHECK(drum["free_surface"]["x_mm"].size() == drum["free_surface"]["h_mm"].size());
  // A bad value exits 2 naming the file, line and key.
  const int bad = runGraintwin(
      "sim" + rig("drum-84mm.toml") + material + " --set fill.fraction=0.9 -o '" + dir + "/bad'",
      dir + "/log.txt");
  CHECK(bad == 2);
  CHECK(readText(dir + "/log.txt").find("fill.fraction") != std::string::npos);
}
