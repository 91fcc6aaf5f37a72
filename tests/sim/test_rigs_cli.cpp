// graintwin sim RIG --material MATERIAL end to end: a small slump from the bundled files with
// --set overrides writes the observables.md keys into summary.json and result.h5; a bad rig
// value exits 2 naming file, line and key.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

const std::string kRoot = GRAINTWIN_SOURCE_DIR;

int runGraintwin(const std::string& args, const std::string& log) {
  const std::string command =
      std::string("'") + GRAINTWIN_BINARY + "' " + args + " > '" + log + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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
  const std::string log = readFile(dir + "/log.txt");
  INFO(log);
  REQUIRE(rc == 0);
  for (const char* f : {"result.h5", "walls.csv", "summary.json"})
    CHECK(std::filesystem::exists(dir + "/out/" + f));
  const auto j = nlohmann::json::parse(readFile(dir + "/out/summary.json"));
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

TEST_CASE("graintwin sim RIG --material exits 2 on a bad rig value, naming file, line and key",
          "[rigs][cli]") {
  const std::string dir = scratch("bad");
  const std::string rig = kRoot + "/datasets/rigs/slump-60mm.toml";
  const int rc = runGraintwin(
      "sim '" + rig + "' --material '" + kRoot +
          "/datasets/materials/washed-coal-dry.toml' --set fill_height_mm=500 -o '" + dir + "/out'",
      dir + "/log.txt");
  CHECK(rc == 2);
  const std::string log = readFile(dir + "/log.txt");
  CHECK_THAT(log, Catch::Contains("slump-60mm.toml:") && Catch::Contains("fill.height_mm"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out/summary.json"));
}
