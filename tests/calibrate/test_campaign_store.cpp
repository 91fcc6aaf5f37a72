// The campaign's bookkeeping: the spec's parsing and checks, the store's round trip and its
// refusal of another campaign, the run seeds and recording names.
#include <filesystem>
#include <fstream>
#include <cmath>
#include <functional>
#include <set>

#include <catch2/catch.hpp>

#include "../input_error_of.h"
#include "graintwin/calibrate/campaign.h"
#include "graintwin/calibrate/campaign_spec.h"
#include "graintwin/calibrate/campaign_store.h"
#include "graintwin/calibrate/twin_observables.h"

using namespace graintwin;
using namespace graintwin::calibrate;
namespace fs = std::filesystem;

namespace {

std::string errorText(const std::function<void()>& f) {
  return graintwin::testing::inputErrorOf(f).what();
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("graintwin-campaign-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

CampaignSpec twoParameterSpec() {
  CampaignSpec s;
  s.recordings = {"/data/a", "/data/b"};
  s.material = "/data/start.toml";
  s.parameters = {parseParameterArgument("particle_particle.rolling_friction=0.01:0.4", "--param 1"),
                  parseParameterArgument("mu_s=0.2:1.0:log", "--param 2")};
  s.budget = 40;
  s.replicates = 2;
  return s;
}

CampaignRun doneRun(int id, double angle) {
  CampaignRun r;
  r.id = id;
  r.batch = id / 2;
  r.purpose = id < 2 ? RunPurpose::start : RunPurpose::proposal;
  r.unit = {0.1 * id, 1.0 / 3.0};
  r.values = {0.01 + 0.39 * r.unit[0], 0.2 * std::pow(5.0, r.unit[1])};
  r.seed = runSeed(7, id);
  r.status = RunStatus::done;
  RecordingResult rr;
  rr.recording = "/data/a";
  rr.values["angle_left_difference_deg"] = {angle, 31.25, 0.86, "deg"};
  rr.wall_time = 5.5;
  r.results = {rr, rr};
  return r;
}

}  // namespace

TEST_CASE("a parameter argument is KEY=LO:HI[:log], named in the error when it is not",
          "[calibrate]") {
  const ParameterRange p = parseParameterArgument("mu_r=0.01:0.4:log", "--param 1");
  CHECK(p.key == "mu_r");
  CHECK(p.lo == 0.01);
  CHECK(p.hi == 0.4);
  CHECK(p.log);
  CHECK_FALSE(parseParameterArgument("mu_r=0.01:0.4", "x").log);
  for (const char* bad : {"mu_r", "mu_r=0.1", "mu_r=a:0.4", "mu_r=0.1:0.4:cubic", "=0:1",
                          "mu_r=0.1:inf"}) {
    const auto e = errorText([&] { parseParameterArgument(bad, "--param 3"); });
    CHECK(e.find("--param 3") != std::string::npos);
  }
}

TEST_CASE("a campaign spec is checked before any run", "[calibrate]") {
  CampaignSpec s = twoParameterSpec();
  CHECK_NOTHROW(checkCampaignSpec(s));
  CHECK(startRunsFor(s) == 8);  // the power of two >= 3 d + 1
  SECTION("a budget that cannot hold the start design and the replicates") {
    s.budget = 19;  // (8 + 2) runs x 2 recordings = 20 simulations
    CHECK(errorText([&] { checkCampaignSpec(s); }).find("20 simulations") != std::string::npos);
  }
  SECTION("a reversed range") {
    s.parameters[0].lo = 0.5;
    CHECK(errorText([&] { checkCampaignSpec(s); }).find("min < max") != std::string::npos);
  }
  SECTION("a log range through zero") {
    s.parameters[1].lo = 0;
    CHECK(errorText([&] { checkCampaignSpec(s); }).find("log range") != std::string::npos);
  }
  SECTION("a key both calibrated and fixed, under its short name") {
    s.fixed = {"particle_particle.static_friction=0.5"};  // --param 2 is mu_s
    CHECK(errorText([&] { checkCampaignSpec(s); }).find("fixed") != std::string::npos);
  }
  SECTION("one key twice, once by its short name") {
    s.parameters[1] = parseParameterArgument("mu_r=0.01:0.2", "--param 2");
    CHECK(errorText([&] { checkCampaignSpec(s); }).find("given twice") != std::string::npos);
  }
  SECTION("a bare key that is no short name") {
    s.parameters[0].key = "rolling_friction";
    CHECK(errorText([&] { checkCampaignSpec(s); }).find("dotted key") != std::string::npos);
  }
  SECTION("a start design of one run, a seed out of range, 17 parameters") {
    s.start_runs = 1;
    CHECK(errorText([&] { checkCampaignSpec(s); }).find("--start-runs") != std::string::npos);
    s.start_runs = 0;
    s.seed = 2000000000000000ull;
    CHECK(errorText([&] { checkCampaignSpec(s); }).find("--seed") != std::string::npos);
    s.seed = 1;
    s.parameters.clear();
    for (int k = 0; k < 17; ++k)
      s.parameters.push_back(
          parseParameterArgument("particle_particle.p" + std::to_string(k) + "=0:1", "p"));
    CHECK(errorText([&] { checkCampaignSpec(s); }).find("at most 16") != std::string::npos);
  }
}

TEST_CASE("the fitted observables are the twin's two-sided metrics, both sides' uncertainty",
          "[calibrate]") {
  const fs::path dir = scratch("observables");
  std::ofstream(dir / "metrics.json") << R"({"metrics": {
    "angle_left_difference_deg": {"experiment": 30.0, "simulation": 28.0, "uncertainty": 1.0,
      "experiment_uncertainty": 0.6, "simulation_uncertainty": 0.8, "unit": "deg",
      "quantity_unit": "deg", "value": -2.0},
    "pile_height_error_rel": {"experiment": 20.0, "simulation": 25.0, "uncertainty": 5.0,
      "unit": "%", "quantity_unit": "mm", "value": 25.0},
    "profile_rmse_mm": {"experiment": null, "simulation": null, "uncertainty": 0.7,
      "unit": "mm", "value": 1.9},
    "column_failed_mismatch": {"experiment": 1.0, "simulation": 1.0, "uncertainty": null,
      "unit": "-", "quantity_unit": "-", "value": 0.0}}})";
  const RecordingResult r = readTwinObservables((dir / "metrics.json").string(), "rec");
  CHECK(r.values.count("profile_rmse_mm") == 0);  // a distance, not fitted
  REQUIRE(r.values.count("angle_left_difference_deg") == 1);
  const ObservableValue& a = r.values.at("angle_left_difference_deg");
  CHECK(a.simulation == 28.0);
  CHECK(a.experiment == 30.0);
  CHECK(a.uncertainty == Approx(1.0).epsilon(1e-12));  // hypot(0.6, 0.8)
  // An older metrics.json without the sides: 5 % of the recording's 20 mm.
  CHECK(r.values.at("pile_height_error_rel").uncertainty == Approx(1.0).epsilon(1e-12));
  CHECK(r.values.at("pile_height_error_rel").unit == "mm");
  CHECK(r.values.at("column_failed_mismatch").uncertainty == 0.5);  // a 0/1 verdict
  std::ofstream(dir / "bad.json") << "{\"metrics\": 3}";
  CHECK(errorText([&] { readTwinObservables((dir / "bad.json").string(), "rec"); })
            .find("metrics.json") != std::string::npos);
}

TEST_CASE("a campaign file written for --resume reads back to the same campaign", "[calibrate]") {
  const fs::path dir = scratch("spec");
  CampaignSpec s = twoParameterSpec();
  s.fixed = {"particle_particle.restitution=0.5"};
  s.seed = 12345;
  s.batch = 3;
  const fs::path file = dir / "campaign.toml";
  std::ofstream(file) << campaignFileText(s);
  const CampaignSpec back = loadCampaignFile(file.string());
  CHECK(campaignFingerprint(back) == campaignFingerprint(s));
  CHECK(back.batch == 3);
  CHECK(back.parameters[1].log);
  std::ofstream(dir / "bad.toml") << "[campaign]\nrecordings = []\nmaterial = \"m.toml\"\n"
                                     "budgett = 3\n";
  CHECK(errorText([&] { loadCampaignFile((dir / "bad.toml").string()); }).find("budgett") !=
        std::string::npos);
}

TEST_CASE("the store keeps every run through a rewrite and refuses another campaign",
          "[calibrate]") {
  const fs::path dir = scratch("store");
  const std::string path = (dir / "campaign.json").string();
  const CampaignSpec spec = twoParameterSpec();
  CampaignStore store(path, campaignFingerprint(spec), 2);
  CampaignRun pending = doneRun(2, 0);
  pending.status = RunStatus::pending;
  pending.results.clear();
  store.propose({doneRun(0, 30.1), doneRun(1, 0.1 + 1.0 / 3.0)});
  store.propose({pending});
  const CampaignStore back = CampaignStore::load(path, campaignFingerprint(spec));
  REQUIRE(back.runs().size() == 3);
  CHECK(back.pending().size() == 1);
  CHECK(back.nextBatch() == 2);
  CHECK(back.batchSize() == 2);
  // Doubles go through the text bit for bit (the resume's proposals depend on them).
  CHECK(back.runs()[1].results[0].values.at("angle_left_difference_deg").simulation ==
        0.1 + 1.0 / 3.0);
  CHECK(back.runs()[1].unit[1] == 1.0 / 3.0);
  CHECK(back.runs()[0].seed == runSeed(7, 0));

  CampaignSpec other = spec;
  other.parameters[0].hi = 0.5;
  const std::string e = errorText([&] { CampaignStore::load(path, campaignFingerprint(other)); });
  CHECK(e.find("another campaign") != std::string::npos);
  CHECK(e.find("0.40000000000000002") != std::string::npos);  // the line that changed

  std::ofstream(dir / "damaged.json") << "{\"schema\": \"graintwin-campaign\", \"runs\": [";
  CHECK(errorText([&] { CampaignStore::load((dir / "damaged.json").string(), ""); })
            .find("damaged") != std::string::npos);
}

TEST_CASE("run seeds are distinct and recording names unique", "[calibrate]") {
  std::set<std::uint64_t> seeds;
  for (int id = 0; id < 1000; ++id) {
    const std::uint64_t s = runSeed(1, id);
    CHECK(s >= 1);
    CHECK(s < 2147483648ull);
    seeds.insert(s);
  }
  CHECK(seeds.size() == 1000);
  CHECK(runSeed(1, 5) != runSeed(2, 5));
  const auto names = recordingNames({"/a/slump", "/b/slump/", "/c/rec.h5", "/d/slump"});
  CHECK(names == std::vector<std::string>{"slump", "slump-2", "rec", "slump-3"});
}
