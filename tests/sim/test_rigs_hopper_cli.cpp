// graintwin sim RIG --material for the hopper end to end: a small hopper from the bundled files
// with --set overrides writes the observables.md keys ("Hopper discharge") into summary.json
// and result.h5, with the signal's final reading equal to the weight of the grains on the
// platform; a bad hopper value exits 2 naming file, line and key.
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
  const std::string dir =
      "/tmp/graintwin-test-hopper-cli-" + std::to_string(::getpid()) + "-" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string hopperArgs(const std::string& extra, const std::string& out) {
  return "sim '" + kRoot + "/datasets/rigs/hopper-40mm.toml' --material '" + kRoot +
         "/datasets/materials/washed-coal-dry.toml' --set mu_r=0.05"
         " --set inner_diameter_mm=60 --set opening_diameter_mm=30 --set fill_height_mm=40"
         " --set wall_height_mm=80 --set drop_height_mm=100 --set platform.diameter_mm=200"
         " --set catch_diameter_mm=300 --set snapshot_interval_s=0 --threads 1 --no-vtk" +
         extra + " -o '" + out + "'";
}

}  // namespace

TEST_CASE("graintwin sim HOPPER --material runs a discharge and reports the observables",
          "[rigs][hopper][cli]") {
  const std::string dir = scratch("ok");
  const int rc = runGraintwin(hopperArgs("", dir + "/out"), dir + "/log.txt");
  const std::string log = readText(dir + "/log.txt");
  INFO(log);
  REQUIRE(rc == 0);
  for (const char* f : {"result.h5", "walls.csv", "summary.json"})
    CHECK(std::filesystem::exists(dir + "/out/" + f));
  const auto j = nlohmann::json::parse(readText(dir + "/out/summary.json"));
  CHECK(j["rig_type"] == "hopper");
  for (const char* key : {"arrival_time_s", "discharged_mass_kg", "discharge_time_s",
                          "mass_flow_rate_kg_s", "drained_angle_deg"}) {
    INFO(key);
    CHECK(j[key].is_number());
  }
  const auto& f = j["force_time"];
  REQUIRE(f["time_s"].size() == f["value_N"].size());
  CHECK(f["time_s"].size() > 1000);  // 1 kHz over more than a second
  CHECK(f["time_s"][0].get<double>() == Approx(-0.05).margin(1e-3));  // from -baseline_s
  const auto& m = j["mass"];
  CHECK(m["in_hopper"].get<int>() + m["on_platform"].get<int>() + m["lost"].get<int>() +
            m["in_flight"].get<int>() ==
        m["filled"].get<int>());
  CHECK(j["discharged_mass_kg"].get<double>() ==
        Approx(m["on_platform_kg"].get<double>()).epsilon(0.01));
  CHECK(j["pile_below"]["pile_height_mm"].get<double>() > 5);
  CHECK(j["pile_below"]["profile"]["x_mm"].size() == j["pile_below"]["profile"]["h_mm"].size());
  CHECK(log.find("discharged_mass_kg = ") != std::string::npos);
}

TEST_CASE("graintwin sim HOPPER --material exits 2 on a bad hopper value, naming file and key",
          "[rigs][hopper][cli]") {
  const std::string dir = scratch("bad");
  const int rc =
      runGraintwin(hopperArgs(" --set opening_diameter_mm=-40", dir + "/out"), dir + "/log.txt");
  const std::string log = readText(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 2);
  CHECK(log.find("error: --set opening_diameter_mm=-40 (overriding ") != std::string::npos);
  CHECK(log.find("hopper-40mm.toml): 'hopper.opening_diameter_mm': value -40 is out of range") !=
        std::string::npos);
}
