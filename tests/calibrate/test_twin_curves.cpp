// The twin's compared curves survive metrics.json (compare writes them, calibrate reads them
// back to the micrometre), and the calibration report overlays the recording, the start
// material's twin and the calibrated one from them.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "graintwin/calibrate/campaign_outputs.h"
#include "graintwin/calibrate/twin_curves.h"
#include "graintwin/compare/comparison.h"
#include "graintwin/compare/metrics_json.h"
#include "graintwin/core/error.h"

using namespace graintwin;

namespace {

// A cone of height H (m) and flank angle 30 deg about x = c on a 1 mm grid over +-100 mm.
compare::Observables cone(double H, double c) {
  compare::Observables o;
  o.pile = compare::PileData{};
  PileProfile p;
  for (int k = -100; k <= 100; ++k) {
    p.x.push_back(k * 1e-3);
    p.h.push_back(std::max(0.0, H - std::abs(k * 1e-3 - c) * std::tan(M_PI / 6)));
  }
  o.pile->profile = p;
  return o;
}

std::string scratch(const std::string& name) {
  return "/tmp/graintwin-test-curves-" + std::to_string(::getpid()) + "-" + name;
}

}  // namespace

TEST_CASE("a twin's curves round-trip through metrics.json", "[calibrate][curves]") {
  const compare::Comparison c = compare::compareObservables(cone(0.04, 0.0), cone(0.035, 0.01));
  REQUIRE(c.pile);
  const std::string path = scratch("metrics.json");
  compare::writeMetricsJson(c, path);
  const calibrate::TwinCurves curves = calibrate::readTwinCurves(path);
  REQUIRE(curves.experiment_profile);
  REQUIRE(curves.simulation_profile);
  CHECK_FALSE(curves.experiment_force);
  const PileProfile& e = c.pile->experiment_centred;
  const PileProfile& s = c.pile->simulation_centred;
  REQUIRE(curves.experiment_profile->size() == e.size());
  REQUIRE(curves.simulation_profile->size() == s.size());
  for (size_t i = 0; i < e.size(); i += 17) {
    CHECK(curves.experiment_profile->x[i] == Approx(e.x[i]).margin(1e-9));
    CHECK(curves.experiment_profile->h[i] == Approx(e.h[i]).margin(1e-9));
  }
  // The simulated cone is centred on its own axis: its top (35 mm) at x = 0.
  const auto top =
      std::max_element(curves.simulation_profile->h.begin(), curves.simulation_profile->h.end());
  CHECK(*top == Approx(0.035).margin(1e-6));
  CHECK(curves.simulation_profile
            ->x[static_cast<size_t>(top - curves.simulation_profile->h.begin())] ==
        Approx(0).margin(1.5e-3));

  // The report's overlays from them.
  calibrate::CampaignSpec spec;
  spec.recordings = {"/data/slump-a"};
  spec.material = "/data/coal.toml";
  spec.parameters = {{"mu_r", 0.01, 0.4, false, "--param 1"}};
  calibrate::CampaignResult r;
  r.posterior.parameters = {{"mu_r", 0.1, 0.1, 0.08, 0.12}};
  calibrate::TwinLinks links;
  links.before = {"twins/slump-a-start/report.html"};
  links.after = {"twins/slump-a-calibrated/report.html"};
  links.before_values.resize(1);
  links.after_values.resize(1);
  links.before_curves = {curves};
  links.after_curves = {curves};
  const std::string html = calibrate::calibrationReportHtml(spec, r, links);
  CHECK(html.find("id='overlay-profile-0'") != std::string::npos);
  CHECK(html.find("calibrated") != std::string::npos);
  std::remove(path.c_str());
}

TEST_CASE("a metrics.json without curves reads as none; a broken one is refused",
          "[calibrate][curves]") {
  const std::string path = scratch("old.json");
  { std::ofstream(path) << "{\"metrics\": {}}"; }
  CHECK_FALSE(calibrate::readTwinCurves(path).experiment_profile);
  {
    std::ofstream(path)
        << "{\"curves\": {\"pile\": {\"experiment\": {\"x_mm\": [1, 2], \"h_mm\": [1]}, "
           "\"simulation\": {\"x_mm\": [], \"h_mm\": []}}}}";
  }
  CHECK_THROWS_WITH(calibrate::readTwinCurves(path), Catch::Contains("differ in length"));
  std::remove(path.c_str());
  CHECK_THROWS_AS(calibrate::readTwinCurves(path), InputError);
}
