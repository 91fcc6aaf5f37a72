#include "graintwin/calibrate/campaign_outputs.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "graintwin/core/config.h"
#include "graintwin/core/number_text.h"
#include "graintwin/sim/rigs/rig_file.h"

namespace graintwin::calibrate {

namespace {

using nlohmann::json;

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

bool isMaterialKey(const std::string& key) {
  const size_t dot = key.find('.');
  return dot != std::string::npos && sim::rigs::isMaterialTable(key.substr(0, dot));
}

json verdictJson(const Verdict& v, const CampaignSpec& spec) {
  json names = json::array();
  for (int i : v.parameters) names.push_back(spec.parameters[static_cast<size_t>(i)].key);
  const char* kind = v.kind == VerdictKind::correlatedPair ? "correlated_pair"
                     : v.kind == VerdictKind::ridge        ? "ridge"
                                                           : "unconstrained";
  return {{"kind", kind},
          {"parameters", names},
          {"correlation", v.correlation},
          {"text", v.text},
          {"separating_observables", v.separatingCandidates}};
}

}  // namespace

std::string calibratedMaterialToml(const CampaignSpec& spec, const CampaignResult& r) {
  std::vector<std::string> overrides;
  std::map<std::string, std::string> comments;  // "table.key" -> comment
  std::ostringstream head;
  head << "# Calibrated by graintwin calibrate (docs/calibrate.md) from " << spec.material
       << "\n# against";
  for (const auto& rec : spec.recordings) head << " " << rec;
  head << "\n# " << r.simulations << " simulations; ended: " << r.end_reason
       << ". Posterior medians with 95 % intervals:\n";
  for (size_t k = 0; k < spec.parameters.size(); ++k) {
    const auto& e = r.posterior.parameters[k];
    const std::string key = sim::rigs::expandKeyAlias(spec.parameters[k].key);
    const std::string interval =
        "95 % interval [" + numberText(e.lo95, 6) + ", " + numberText(e.hi95, 6) + "]";
    head << "#   " << key << " = " << numberText(e.median, 6) << "  (" << interval << ")\n";
    if (!isMaterialKey(key)) {
      head << "#     (a rig key: not written below; give it to the twin with --set)\n";
      continue;
    }
    overrides.push_back(key + "=" + numberText(e.median, 17));
    comments[key] = "# calibrated: " + interval;
  }
  for (const auto& f : spec.fixed) {
    const std::string key = sim::rigs::expandKeyAlias(f.substr(0, f.find('=')));
    if (isMaterialKey(key)) {
      overrides.insert(overrides.begin(), key + f.substr(f.find('=')));
      head << "#   " << key << f.substr(f.find('=')) << "  (fixed for the campaign)\n";
    }
  }
  for (const auto& v : r.verdicts) head << "# not identified: " << v.text << "\n";
  const std::string body = ConfigTable::fromFile(spec.material, overrides).toToml();
  std::istringstream lines(body);
  std::ostringstream out;
  out << head.str() << "\n";
  std::string section;
  for (std::string line; std::getline(lines, line);) {
    const std::string t = trim(line);
    if (t.size() > 2 && t.front() == '[' && t[1] != '[') section = t.substr(1, t.find(']') - 1);
    const size_t eq = t.find(" = ");
    if (eq != std::string::npos) {
      const auto it = comments.find(section + "." + t.substr(0, eq));
      if (it != comments.end()) line += "  " + it->second;
    }
    out << line << "\n";
  }
  return out.str();
}

std::vector<std::string> nonMaterialOverrides(const std::vector<std::string>& overrides) {
  std::vector<std::string> out;
  for (const auto& f : overrides)
    if (!isMaterialKey(sim::rigs::expandKeyAlias(f.substr(0, f.find('='))))) out.push_back(f);
  return out;
}

std::vector<std::string> calibratedRigOverrides(const CampaignSpec& spec, const CampaignResult& r) {
  std::vector<std::string> out;
  for (size_t k = 0; k < spec.parameters.size(); ++k) {
    const std::string key = sim::rigs::expandKeyAlias(spec.parameters[k].key);
    if (!isMaterialKey(key))
      out.push_back(key + "=" + numberText(r.posterior.parameters[k].median, 17));
  }
  return out;
}

std::string calibrationJson(const CampaignSpec& spec, const CampaignResult& r) {
  json params = json::array();
  for (size_t k = 0; k < spec.parameters.size(); ++k) {
    const auto& p = spec.parameters[k];
    const auto& e = r.posterior.parameters[k];
    params.push_back({{"key", p.key},
                      {"range", {p.lo, p.hi}},
                      {"scale", p.log ? "log" : "linear"},
                      {"median", e.median},
                      {"mode", e.mode},
                      {"interval95", {e.lo95, e.hi95}}});
  }
  json corr = json::array();
  for (Eigen::Index i = 0; i < r.posterior.correlation.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < r.posterior.correlation.cols(); ++j)
      row.push_back(r.posterior.correlation(i, j));
    corr.push_back(row);
  }
  json targets = json::array();
  for (const auto& t : r.targets)
    targets.push_back({{"observable", t.name},
                       {"recording_value", t.value},
                       {"measurement_sd", t.measurementSd},
                       {"scatter_sd", t.scatterSd},
                       {"scatter_degrees_of_freedom", t.scatterDegreesOfFreedom},
                       {"posterior_sd", std::sqrt(posteriorVariance(t))}});
  json sens = json::object();
  for (size_t i = 0; i < r.sensitivities.observables.size(); ++i) {
    json row = json::object();
    for (size_t k = 0; k < spec.parameters.size(); ++k)
      row[spec.parameters[k].key] =
          r.sensitivities.jacobian(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
    sens[r.sensitivities.observables[i]] = row;
  }
  json verdicts = json::array();
  for (const auto& v : r.verdicts) verdicts.push_back(verdictJson(v, spec));
  json runs = json::array();
  for (size_t i = 0; i < r.runs.size(); ++i) {
    const auto& run = r.runs[i];
    json x = {
        {"id", run.id},         {"batch", run.batch}, {"purpose", runPurposeName(run.purpose)},
        {"values", run.values}, {"seed", run.seed},   {"status", runStatusName(run.status)}};
    if (std::isfinite(r.misfit[i])) x["misfit"] = r.misfit[i];
    runs.push_back(x);
  }
  json j = {{"schema", "graintwin-calibration"},
            {"schema_version", 1},
            {"material_start", spec.material},
            {"recordings", spec.recordings},
            {"parameters", params},
            {"correlation", corr},
            {"targets", targets},
            {"sensitivity_per_unit_range_over_sigma", sens},
            {"identifiable", r.verdicts.empty()},
            {"verdicts", verdicts},
            {"end_reason", r.end_reason},
            {"simulations", r.simulations},
            {"simulation_wall_time_s", r.wall_time},
            {"best_run", r.best_run},
            {"posterior_acceptance_rate", r.posterior.acceptanceRate},
            {"runs", runs}};
  return j.dump(1) + "\n";
}

}  // namespace graintwin::calibrate
