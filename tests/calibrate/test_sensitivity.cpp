// The sensitivity study's analysis against hand computations: runs whose observables are a
// known linear response plus known scatter give the change, its Student-t interval and the
// verdict "moves it"; the seed's trends are read from those effects as rigs.md states them.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "graintwin/calibrate/sensitivity_study.h"
#include "graintwin/core/student_t.h"
#include "graintwin/core/error.h"

using namespace graintwin;
using namespace graintwin::calibrate;

namespace {

CampaignSpec studySpec() {
  CampaignSpec s;
  s.mode = CampaignMode::sensitivity;
  s.recordings = {"/data/slump-a"};
  s.material = "/data/coal.toml";
  s.parameters = {{"mu_s", 0.3, 0.8, false, "--param 1"},
                  {"mu_r", 0.005, 0.3, false, "--param 2"},
                  {"cor", 0.3, 0.8, false, "--param 3"}};
  s.replicates = 2;
  s.budget = 14;
  return s;
}

// A done run at `unit` whose height is 40 mm + `height_per_unit` . unit + noise, and whose left
// and right flank angles respond to mu_s only.
CampaignRun run(int id, std::vector<double> unit, double noise) {
  CampaignRun r;
  r.id = id;
  r.unit = unit;
  r.status = RunStatus::done;
  RecordingResult x;
  x.recording = "/data/slump-a";
  const double height = 40 + 2 * (unit[0] - 0.5) + 20 * (unit[1] - 0.5) + noise;
  const double angle = 30 + 8 * (unit[0] - 0.5) + noise;
  x.values["pile_height_error_rel"] = {height, 41, 0.5, "mm"};
  x.values["angle_left_difference_deg"] = {angle, 31, 0.5, "deg"};
  x.values["angle_right_difference_deg"] = {angle - 0.2, 31, 0.5, "deg"};
  r.results = {x};
  return r;
}

const SensitivityEffect& effect(const SensitivityResult& r, const std::string& observable,
                                size_t p) {
  for (const auto& e : r.effects)
    if (e.observable == observable && e.parameter == p) return e;
  FAIL("no effect of parameter " << p << " on " << observable);
  throw;
}

}  // namespace

TEST_CASE("sensitivity: the change, its t interval and the seed's trends 1-3",
          "[calibrate][sensitivity]") {
  const CampaignSpec spec = studySpec();
  checkCampaignSpec(spec);
  CHECK(sensitivityPoints(spec) == 7);
  SensitivityResult r;
  // Two seeds per point, noise -0.5 and +0.5: every point's sample sd is 0.7071, pooled the same
  // with 7 degrees of freedom.
  int id = 0;
  for (double noise : {-0.5, 0.5}) {
    r.runs.push_back(run(id++, {0.5, 0.5, 0.5}, noise));
    for (size_t p = 0; p < 3; ++p)
      for (double end : {0.0, 1.0}) {
        std::vector<double> u = {0.5, 0.5, 0.5};
        u[p] = end;
        r.runs.push_back(run(id++, u, noise));
      }
  }
  analyseSensitivity(spec, r);
  const auto& h_r = effect(r, "slump-a.pile_height_error_rel", 1);
  CHECK(h_r.change == Approx(20));
  CHECK(h_r.centre_mean == Approx(40));
  CHECK(h_r.relative_change == Approx(0.5));
  CHECK(h_r.scatter == Approx(std::sqrt(0.5)));
  CHECK(h_r.degrees_of_freedom == 7);
  const double half = stats::studentTQuantile(0.975, 7) * std::sqrt(0.5) * std::sqrt(1.0);
  CHECK(h_r.change_lo95 == Approx(20 - half));
  CHECK(h_r.change_hi95 == Approx(20 + half));
  CHECK(h_r.moves);
  CHECK(h_r.low == 0.005);
  const auto& h_s = effect(r, "slump-a.pile_height_error_rel", 0);
  CHECK(h_s.change == Approx(2));
  CHECK(h_s.moves);  // 2 > 2.365 x 0.707 = 1.67
  const auto& h_e = effect(r, "slump-a.pile_height_error_rel", 2);
  CHECK(h_e.change == Approx(0).margin(1e-12));
  CHECK_FALSE(h_e.moves);
  CHECK(effect(r, "slump-a.angle_left_difference_deg", 0).change == Approx(8));
  REQUIRE(r.trends.size() == 7);
  CHECK(r.trends[0].number == 1);
  CHECK(r.trends[0].status == "reproduced");  // mu_r moves the height 10x more than mu_s
  CHECK(r.trends[1].status == "reproduced");  // mu_r 0.005 = 0.9 % of mu_s: 25 % lower pile
  CHECK(r.trends[2].status == "reproduced");  // cor moves nothing
  CHECK(r.trends[3].status == "not tested");  // one recording
  CHECK(r.trends[4].status == "not tested");  // no bulk density
  CHECK(r.trends[5].status == "not tested");
  CHECK(r.trends[6].status == "not tested");
  CHECK(r.trends[0].evidence.find(
            "mu_r from 0.005 to 0.3 moves the slump-a: pile height by 20 mm") != std::string::npos);
  CHECK(observableQuantity("slump-a.angle_left_difference_deg") == "slump-a: left flank angle");
  // The report and the JSON carry the table and the trends.
  const std::string html = sensitivityReportHtml(spec, r);
  CHECK(html.find("id='effects'") != std::string::npos);
  CHECK(html.find("id='trends'") != std::string::npos);
  CHECK(html.find("id='plot-response-0'") != std::string::npos);
  CHECK(sensitivityJson(spec, r).find("\"moves\": true") != std::string::npos);
}

TEST_CASE("sensitivity: trend 1 not reproduced when mu_s moves the height more",
          "[calibrate][sensitivity]") {
  const CampaignSpec spec = studySpec();
  std::vector<SensitivityEffect> effects(2);
  for (size_t p = 0; p < 2; ++p) {
    effects[p].observable = "slump-a.pile_height_error_rel";
    effects[p].parameter = p;
    effects[p].moves = true;
  }
  effects[0].relative_change = 0.3;  // mu_s
  effects[1].relative_change = 0.1;  // mu_r
  CHECK(seedTrends(spec, effects)[0].status == "not reproduced");
  effects[1].relative_change = -0.4;
  CHECK(seedTrends(spec, effects)[0].status == "reproduced");
}

TEST_CASE("sensitivity: too few seeds or too small a budget is refused before any run",
          "[calibrate][sensitivity]") {
  CampaignSpec spec = studySpec();
  spec.replicates = 1;
  CHECK_THROWS_WITH(checkCampaignSpec(spec), Catch::Contains("at least 2 seeds per point"));
  spec.replicates = 2;
  spec.budget = 13;
  CHECK_THROWS_WITH(checkCampaignSpec(spec),
                    Catch::Contains("runs 7 points x 2 seeds x 1 recordings = 14 simulations"));
  // The mode is part of the campaign's identity (a calibration store is not resumed as one).
  spec.budget = 14;
  CampaignSpec calibration = spec;
  calibration.mode = CampaignMode::calibrate;
  CHECK(campaignFingerprint(spec) != campaignFingerprint(calibration));
  // campaign.toml keeps it: --resume continues a study as a study.
  const std::string path =
      "/tmp/graintwin-test-sensitivity-" + std::to_string(::getpid()) + ".toml";
  {
    std::ofstream out(path);
    out << campaignFileText(spec);
  }
  CHECK(loadCampaignFile(path).mode == CampaignMode::sensitivity);
  CHECK(campaignFingerprint(loadCampaignFile(path)) == campaignFingerprint(spec));
  std::remove(path.c_str());
}
