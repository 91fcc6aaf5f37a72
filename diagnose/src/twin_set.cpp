#include "twin_set.h"

#include <filesystem>

#include "graintwin/calibrate/campaign_outputs.h"
#include "graintwin/calibrate/twin_observables.h"
#include "graintwin/core/error.h"

namespace graintwin::diagnose {

namespace {

namespace fs = std::filesystem;

calibrate::SimulationTask twinTask(const TwinRequest& q, size_t k, const std::string& output,
                                   int threads) {
  const auto& spec = *q.spec;
  calibrate::SimulationTask t;
  t.recording = k;
  t.output = output;
  auto& a = t.arguments;
  a = {"twin", spec.recordings[k], "--material", q.material};
  // The material holds the fixed and calibrated material keys; rig keys stay --set.
  for (const auto& f : calibrate::nonMaterialOverrides(spec.fixed)) a.insert(a.end(), {"--set", f});
  for (const auto& f : calibrate::calibratedRigOverrides(spec, *q.result))
    a.insert(a.end(), {"--set", f});
  a.insert(a.end(), {"--set", "run.seed=" + std::to_string(q.seed + k)});
  if (!spec.rig.empty()) a.insert(a.end(), {"--rig", spec.rig});
  if (!spec.rigs_dir.empty()) a.insert(a.end(), {"--rigs-dir", spec.rigs_dir});
  if (!spec.tolerances.empty()) a.insert(a.end(), {"--tolerances", spec.tolerances});
  a.insert(a.end(), {"--replicates", "1", "--threads", std::to_string(threads), "-o", output});
  return t;
}

}  // namespace

TwinSet runTwinSet(const TwinRequest& q, const std::string& directory,
                   const std::vector<calibrate::Target>& targets, calibrate::RunExecutor& executor,
                   const DiagnosisOptions& o, int& ran, double& wall_time) {
  const auto names = calibrate::recordingNames(q.spec->recordings);
  TwinSet set;
  set.material = q.material;
  set.values.resize(names.size());
  std::vector<calibrate::SimulationTask> tasks;
  for (size_t k = 0; k < names.size(); ++k) {
    const fs::path rel = fs::path(q.folder) / "twins" / names[k];
    set.reports.push_back((rel / "report.html").string());
    const std::string out = (fs::path(directory) / rel).string();
    if (!fs::exists(fs::path(out) / "metrics.json"))
      tasks.push_back(twinTask(q, k, out, o.threads_per_run));
  }
  std::string failures;
  executor.run(
      tasks,
      [&](const calibrate::SimulationTask& t, const calibrate::TaskOutcome& outcome) {
        if (outcome.stopped) return;
        wall_time += outcome.wall_time;
        if (outcome.exit_code != 0)
          failures += " " + names[t.recording] + " (exit " + std::to_string(outcome.exit_code) +
                      ", " + outcome.log_path + ")";
      },
      [&] { return o.stop && o.stop(); });
  if (!failures.empty() && o.progress)
    o.progress("diagnose: warning: the twins of " + q.material + " failed:" + failures);
  for (size_t k = 0; k < names.size(); ++k) {
    const fs::path metrics = fs::path(directory) / q.folder / "twins" / names[k] / "metrics.json";
    if (!fs::exists(metrics)) continue;
    set.values[k] = calibrate::readTwinObservables(metrics.string(), q.spec->recordings[k]);
    ++ran;
  }
  set.residuals = normalisedResiduals(targets, names, set.values);
  set.gap = gap(set.residuals);
  return set;
}

}  // namespace graintwin::diagnose
