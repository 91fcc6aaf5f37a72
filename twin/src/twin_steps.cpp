#include "twin_steps.h"

#include <filesystem>

#include "graintwin/compare/metrics_json.h"
#include "graintwin/compare/report_html.h"
#include "graintwin/compare/tolerances.h"
#include "replicate_runs.h"

namespace graintwin::twin::detail {

namespace fs = std::filesystem;

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<std::string> rigOverrides(const TwinOptions& o, const ExperimentSource& e,
                                      RigSelection& rig) {
  rig = selectRig(e.record.manifest, e.folder, o.rig,
                  o.rigs_dir.empty() ? bundledRigsDir() : o.rigs_dir);
  std::vector<std::string> overrides = rig.overrides;
  overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
  return overrides;
}

compare::CompareSettings compareSettings(const TwinOptions& o, const ExperimentSource& e) {
  compare::CompareSettings settings;
  if (!o.tolerances.empty()) settings.tolerances = compare::readTolerancesFile(o.tolerances);
  settings.title = e.record.manifest.id + ": " + ingest::rigTypeName(e.record.manifest.rig.type) +
                   " recording vs simulation";
  return settings;
}

void writeOutputs(const std::string& output, TwinResult& result) {
  fs::create_directories(output);
  result.metrics_json = (fs::path(output) / "metrics.json").string();
  result.report_html = (fs::path(output) / "report.html").string();
  compare::writeMetricsJson(result.comparison, result.metrics_json);
  compare::writeReport(result.comparison, result.report_html);
}

void addReplicateProvenance(compare::Provenance& p, const std::vector<std::uint64_t>& seeds,
                            size_t jobs) {
  p.parameters.push_back({"replicates", std::to_string(seeds.size())});
  p.parameters.push_back({"seeds", seedsText(seeds)});
  p.parameters.push_back({"replicates run at once", std::to_string(jobs)});
}

void addReplicateWarnings(std::vector<std::string>& out, const std::vector<std::string>& warnings,
                          std::uint64_t seed, size_t replicates) {
  for (const std::string& w : warnings)
    out.push_back(replicates > 1 ? "replicate seed " + std::to_string(seed) + ": " + w : w);
}

std::vector<std::string> warningsBeforeRun(const ExperimentSource& e,
                                           const std::vector<std::string>& plausibility,
                                           const WarningSink& warn) {
  std::vector<std::string> out = e.warnings;
  out.insert(out.end(), plausibility.begin(), plausibility.end());
  if (warn)
    for (const std::string& w : out) warn(w);
  return out;
}

}  // namespace graintwin::twin::detail
