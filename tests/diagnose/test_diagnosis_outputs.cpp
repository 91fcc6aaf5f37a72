// What a diagnosis writes (diagnose/diagnosis_outputs.h), from a result made by hand: the
// verdict, the named effect with its strength, the gap's shrink, a tie and what separates it,
// in diagnosis.json, the material's header and the report.
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "graintwin/diagnose/diagnosis_outputs.h"

using namespace graintwin;
using namespace graintwin::diagnose;
namespace fs = std::filesystem;

namespace {

TwinSet twinWith(double z_angle, double z_height) {
  TwinSet t;
  t.residuals = {{"slump", "angle_left_difference_deg", "deg", 30 + 2 * z_angle, 30, 2, z_angle},
                 {"slump", "pile_height_error_rel", "mm", 28 + z_height, 28, 1, z_height}};
  t.gap = gap(t.residuals);
  t.reports = {"baseline/twins/slump/report.html"};
  return t;
}

CandidateResult calibrated(const char* id, double criterion, double strength) {
  CandidateResult c;
  c.candidate.effect = &effectById(id);
  c.calibrated = true;
  c.added_parameters = 1;
  c.criterion = criterion;
  c.strength_key = "particle_particle.rolling_friction";
  c.strength = strength;
  c.strength_lo = 0.8 * strength;
  c.strength_hi = 1.2 * strength;
  c.twin = twinWith(0.5, -1.0);
  return c;
}

// A diagnosis that named rolling resistance in round 1, its material in `dir`.
DiagnosisResult named(const fs::path& dir) {
  DiagnosisResult r;
  Round round;
  round.before = twinWith(-4, -12);
  round.adequacy = testAdequacy(round.before.residuals);
  round.signature = residualSignature(round.before.residuals);
  round.candidates = {calibrated("linear_cohesion", 40, 2e6),
                      calibrated("rolling_resistance", 3.25, 0.21)};
  round.winner = 1;
  round.verdict = "missing effect: rolling resistance";
  r.rounds = {round};
  r.verdict = "missing effect";
  r.verdict_text = "Round 1: missing effect: rolling resistance, mu_r = 0.21.";
  r.gap_before = round.before.gap;
  r.final_twins = round.candidates[1].twin;
  r.gap_after = r.final_twins.gap;
  r.final_material = "round-1/rolling_resistance/campaign/material.toml";
  fs::create_directories(dir / "round-1/rolling_resistance/campaign");
  std::ofstream(dir / r.final_material) << "[contact_models]\nrolling_model = 'edem'\n";
  return r;
}

}  // namespace

TEST_CASE("diagnosis outputs: the named effect, its strength and the gap", "[diagnose]") {
  const fs::path dir = fs::temp_directory_path() / "graintwin-diagnose-outputs";
  fs::remove_all(dir);
  DiagnosisSpec spec;
  spec.model.material = "/models/no-rolling.toml";
  spec.model.recordings = {"/recordings/slump"};
  const DiagnosisResult r = named(dir);
  CHECK(r.gap_before == Approx(16 + 144));
  CHECK(gapShrink(r) == Approx(1 - 1.25 / 160));
  const auto j = nlohmann::json::parse(diagnosisJson(spec, r));
  CHECK(j["verdict"] == "missing effect");
  REQUIRE(j["named_effects"].size() == 1);
  CHECK(j["named_effects"][0]["effect"] == "rolling_resistance");
  CHECK(j["named_effects"][0]["confident"] == true);
  CHECK(j["named_effects"][0]["strength"]["median"] == 0.21);
  CHECK(j["named_effects"][0]["gap_after"] == Approx(1.25));
  CHECK(j["gap_shrink"] == Approx(1 - 1.25 / 160));
  CHECK(j["rounds"][0]["winner"] == "rolling_resistance");
  CHECK(j["rounds"][0]["candidates"][0]["criterion_aic"] == 40.0);
  CHECK(j["rounds"][0]["adequacy"]["adequate"] == false);
  CHECK(j["rounds"][0]["signature"][1]["sign"] == -1);
  const std::string toml = diagnosisMaterialToml(r, dir.string());
  CHECK(toml.rfind("# graintwin diagnose (docs/diagnose.md): missing effect.\n", 0) == 0);
  CHECK(toml.find("160 -> 1.25") != std::string::npos);
  CHECK(toml.find("rolling_model = 'edem'") != std::string::npos);
  const std::string html = diagnosisReportHtml(spec, r, dir.string());
  for (const char* id : {"id='verdict'", "id='gap'", "id='plot-residuals'", "id='before-after'",
                         "id='plot-gap'", "id='candidates-1'", "<b>named</b>"})
    CHECK(html.find(id) != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("diagnosis outputs: a tie is reported with what would separate it", "[diagnose]") {
  const fs::path dir = fs::temp_directory_path() / "graintwin-diagnose-tie";
  fs::remove_all(dir);
  DiagnosisResult r = named(dir);
  r.rounds[0].not_separable = {0};
  r.rounds[0].separating = "between rolling resistance and linear cohesion: a hopper recording";
  r.verdict = "not separable";
  const auto j = nlohmann::json::parse(diagnosisJson({}, r));
  CHECK(j["verdict"] == "not separable");
  CHECK(j["named_effects"][0]["confident"] == false);
  CHECK(j["rounds"][0]["not_separable_from_winner"][0] == "linear_cohesion");
  CHECK(j["rounds"][0]["would_separate"] == r.rounds[0].separating);
  CHECK(diagnosisReportHtml({}, r, dir.string()).find("not separable from the named one") !=
        std::string::npos);
  fs::remove_all(dir);
}
