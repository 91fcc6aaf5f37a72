#include "graintwin/diagnose/diagnosis_outputs.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "graintwin/core/error.h"
#include "number_words.h"

namespace graintwin::diagnose {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json residualsJson(const std::vector<Residual>& residuals) {
  json a = json::array();
  for (const auto& r : residuals)
    a.push_back({{"recording", r.recording},
                 {"observable", r.observable},
                 {"unit", r.unit},
                 {"simulation", r.simulation},
                 {"experiment", r.experiment},
                 {"sigma", r.sigma},
                 {"z", r.z}});
  return a;
}

json twinJson(const TwinSet& t) {
  return {{"material", t.material},
          {"reports", t.reports},
          {"gap", t.gap},
          {"residuals", residualsJson(t.residuals)}};
}

json candidateJson(const CandidateResult& c) {
  const Effect& e = *c.candidate.effect;
  json params = json::array();
  for (const auto& p : c.candidate.change.parameters)
    params.push_back(
        {{"key", p.key}, {"range", {p.lo, p.hi}}, {"scale", p.log ? "log" : "linear"}});
  json j = {{"effect", e.id},
            {"name", e.name},
            {"applies", c.candidate.why_not.empty()},
            {"material_change", c.candidate.change.switches},
            {"appends_shapes", !c.candidate.change.appended_toml.empty()},
            {"new_parameters", params},
            {"signature_explained_sigma", c.candidate.match.explained},
            {"signature_contradicted_sigma", c.candidate.match.contradicted},
            {"calibrated", c.calibrated}};
  if (!c.skipped.empty()) j["skipped"] = c.skipped;
  if (!c.calibrated) return j;
  json fitted = json::object();
  for (size_t k = 0; k < c.spec.parameters.size(); ++k) {
    const auto& est = c.campaign.posterior.parameters[k];
    fitted[c.spec.parameters[k].key] = {{"median", est.median},
                                        {"interval95", {est.lo95, est.hi95}}};
  }
  j["directory"] = c.directory;
  j["fitted"] = fitted;
  j["added_parameters"] = c.added_parameters;
  j["gap"] = c.twin.gap;
  j["criterion_aic"] = c.criterion;
  j["simulations"] = c.campaign.simulations;
  j["twin"] = twinJson(c.twin);
  if (!c.strength_key.empty())
    j["strength"] = {{"key", c.strength_key},
                     {"median", c.strength},
                     {"interval95", {c.strength_lo, c.strength_hi}}};
  return j;
}

json roundJson(const Round& r) {
  json sig = json::array();
  for (const auto& item : r.signature.items)
    sig.push_back({{"recording", item.residual.recording},
                   {"observable", item.residual.observable},
                   {"quantity", quantityName(item.quantity)},
                   {"z", item.residual.z},
                   {"sign", item.sign},
                   {"text", item.text}});
  json cands = json::array();
  for (const auto& c : r.candidates) cands.push_back(candidateJson(c));
  json tied = json::array();
  for (int k : r.not_separable)
    tied.push_back(r.candidates[static_cast<size_t>(k)].candidate.effect->id);
  json j = {{"round", r.index},
            {"start_material", r.start_material},
            {"before", twinJson(r.before)},
            {"adequacy",
             {{"chi_square", r.adequacy.chi_square},
              {"dof", r.adequacy.dof},
              {"p_value", r.adequacy.p_value},
              {"alpha", r.adequacy.alpha},
              {"adequate", r.adequacy.adequate},
              {"text", r.adequacy.text}}},
            {"signature", sig},
            {"signature_text", r.signature.text},
            {"candidates", cands},
            {"not_separable_from_winner", tied},
            {"verdict", r.verdict}};
  if (r.winner >= 0) j["winner"] = r.candidates[static_cast<size_t>(r.winner)].candidate.effect->id;
  if (!r.separating.empty()) j["would_separate"] = r.separating;
  return j;
}

json namedJson(const DiagnosisResult& r) {
  json a = json::array();
  for (const auto& round : r.rounds) {
    if (round.winner < 0) continue;
    const auto& w = round.candidates[static_cast<size_t>(round.winner)];
    json x = {{"effect", w.candidate.effect->id},
              {"name", w.candidate.effect->name},
              {"round", round.index},
              {"signature", round.signature.text},
              {"criterion_aic", w.criterion},
              {"gap_before", round.before.gap},
              {"gap_after", w.twin.gap},
              {"confident", round.not_separable.empty()}};
    if (!w.strength_key.empty())
      x["strength"] = {{"key", w.strength_key},
                       {"median", w.strength},
                       {"interval95", {w.strength_lo, w.strength_hi}}};
    a.push_back(x);
  }
  return a;
}

// `text` as comment lines of at most about 96 characters, broken at spaces.
std::string commentLines(const std::string& text) {
  std::ostringstream out;
  std::istringstream words(text);
  std::string line = "#  ";
  for (std::string w; words >> w;) {
    if (line.size() + w.size() > 96 && line.size() > 3) {
      out << line << "\n";
      line = "#  ";
    }
    line += (line.size() > 3 ? " " : "") + w;
  }
  if (line.size() > 3) out << line << "\n";
  return out.str();
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read " + path, GT_CODE_LOCATION);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

double gapShrink(const DiagnosisResult& r) {
  return r.gap_before > 0 ? 1.0 - r.gap_after / r.gap_before : 0.0;
}

std::string diagnosisMaterialToml(const DiagnosisResult& r, const std::string& directory) {
  std::ostringstream s;
  s << "# graintwin diagnose (docs/diagnose.md): " << r.verdict << ".\n";
  s << commentLines(r.verdict_text);
  s << "# The gap (sum of squared normalised residuals) " << number(r.gap_before, 4) << " -> "
    << number(r.gap_after, 4) << "; from " << r.final_material << ".\n\n";
  s << readText((fs::path(directory) / r.final_material).string());
  return s.str();
}

std::string diagnosisJson(const DiagnosisSpec& spec, const DiagnosisResult& r) {
  json rounds = json::array();
  for (const auto& round : r.rounds) rounds.push_back(roundJson(round));
  json j = {{"schema", "graintwin-diagnosis"},
            {"schema_version", 1},
            {"model", spec.model.material},
            {"recordings", spec.model.recordings},
            {"verdict", r.verdict},
            {"verdict_text", r.verdict_text},
            {"named_effects", namedJson(r)},
            {"gap_before", r.gap_before},
            {"gap_after", r.gap_after},
            {"gap_shrink", gapShrink(r)},
            {"gap_definition",
             "sum over the recordings' observables of z^2, z = (simulated - "
             "recorded) / sqrt(measurement sd^2 + run-to-run sd^2)"},
            {"criterion",
             "AIC with known variances: twin gap + 2 x added parameters; ties "
             "within max(2, sqrt(2 n)) are not separable"},
            {"twin_before", twinJson(r.rounds.empty() ? TwinSet{} : r.rounds.front().before)},
            {"twin_after", twinJson(r.final_twins)},
            {"final_material_source", r.final_material},
            {"rounds", rounds},
            {"budget", spec.budget},
            {"simulations", r.simulations},
            {"twin_simulations", r.twin_simulations},
            {"simulation_wall_time_s", r.wall_time},
            {"baseline_simulations", r.baseline.simulations},
            {"baseline_end_reason", r.baseline.end_reason}};
  return j.dump(1) + "\n";
}

}  // namespace graintwin::diagnose
