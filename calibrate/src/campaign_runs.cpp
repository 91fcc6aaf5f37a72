#include "campaign_runs.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "graintwin/calibrate/twin_observables.h"
#include "graintwin/core/error.h"
#include "graintwin/core/number_text.h"

namespace graintwin::calibrate::detail {

namespace {

namespace fs = std::filesystem;

void say(const CampaignOptions& o, const std::string& line) {
  if (o.progress) o.progress(line);
}

}  // namespace

ParameterSpace spaceOf(const CampaignSpec& spec) {
  std::vector<Parameter> p;
  for (const auto& r : spec.parameters)
    p.push_back({r.key, r.lo, r.hi, r.log ? Scale::log : Scale::linear});
  return ParameterSpace(p);
}

std::string runFolder(const std::string& dir, int id) {
  char name[32];
  std::snprintf(name, sizeof name, "%04d", id);
  return (fs::path(dir) / "runs" / name).string();
}

SimulationTask taskFor(const CampaignSpec& spec, const CampaignOptions& o, const std::string& dir,
                       const CampaignRun& run, size_t rec, const std::string& rec_name) {
  SimulationTask t;
  t.run = run.id;
  t.recording = rec;
  t.output = (fs::path(runFolder(dir, run.id)) / rec_name).string();
  auto& a = t.arguments;
  a = {"twin", spec.recordings[rec], "--material", spec.material};
  for (const auto& f : spec.fixed) a.insert(a.end(), {"--set", f});
  for (size_t k = 0; k < spec.parameters.size(); ++k)
    a.insert(a.end(), {"--set", spec.parameters[k].key + "=" + numberText(run.values[k])});
  // Each recording's simulation its own seed: repeat recordings of one rig are then
  // independent replicates, not one simulation run several times.
  a.insert(a.end(), {"--set", "run.seed=" + std::to_string(run.seed + rec)});
  if (!spec.rig.empty()) a.insert(a.end(), {"--rig", spec.rig});
  if (!spec.rigs_dir.empty()) a.insert(a.end(), {"--rigs-dir", spec.rigs_dir});
  if (!spec.tolerances.empty()) a.insert(a.end(), {"--tolerances", spec.tolerances});
  // One simulation per task: the campaign runs its replicates itself, as runs of its own.
  a.insert(a.end(), {"--replicates", "1", "--threads", std::to_string(o.threads_per_run),
                     "--figures", "1", "-o", t.output});
  return t;
}

void execute(const std::vector<CampaignRun>& runs, const CampaignSpec& spec, const std::string& dir,
             RunExecutor& executor, CampaignStore& store, const CampaignOptions& o) {
  if (runs.empty()) return;
  const std::vector<std::string> names = recordingNames(spec.recordings);
  std::vector<SimulationTask> tasks;
  std::map<int, CampaignRun> open;
  std::map<int, size_t> left;
  for (const auto& r : runs) {
    open[r.id] = r;
    open[r.id].results.assign(spec.recordings.size(), {});
    left[r.id] = spec.recordings.size();
    for (size_t k = 0; k < spec.recordings.size(); ++k)
      tasks.push_back(taskFor(spec, o, dir, r, k, names[k]));
  }
  auto done = [&](const SimulationTask& t, const TaskOutcome& outcome) {
    CampaignRun& r = open.at(t.run);
    if (outcome.exit_code != 0) {
      r.status = RunStatus::failed;
      r.message += names[t.recording] + ": exit " + std::to_string(outcome.exit_code) + ", " +
                   outcome.log_path + ":\n" + outcome.log_tail;
    } else {
      try {
        r.results[t.recording] =
            readTwinObservables(t.output + "/metrics.json", spec.recordings[t.recording]);
        r.results[t.recording].wall_time = outcome.wall_time;
      } catch (const InputError& e) {
        r.status = RunStatus::failed;
        r.message += e.what();
      }
    }
    if (--left.at(t.run) > 0) return;
    if (r.status == RunStatus::pending) r.status = RunStatus::done;
    store.finish(r);
    std::ostringstream line;
    line << "calibrate: run " << r.id << " (" << runPurposeName(r.purpose) << ") "
         << runStatusName(r.status) << ":";
    for (size_t k = 0; k < spec.parameters.size(); ++k)
      line << " " << spec.parameters[k].key << "=" << r.values[k];
    line << " seed " << r.seed << " [" << outcome.wall_time << " s]";
    say(o, line.str());
  };
  executor.run(tasks, done, o.stop);
}

CampaignRun newRun(const CampaignSpec& spec, const ParameterSpace& space, int id, int batch,
                   RunPurpose purpose, const Eigen::VectorXd& unit) {
  CampaignRun r;
  r.id = id;
  r.batch = batch;
  r.purpose = purpose;
  r.unit.assign(unit.data(), unit.data() + unit.size());
  const Eigen::VectorXd v = space.fromUnit(unit);
  r.values.assign(v.data(), v.data() + v.size());
  r.seed = runSeed(spec.seed, id);
  return r;
}

CampaignStore openStore(const CampaignSpec& spec, const std::string& directory,
                        RunExecutor& executor, const CampaignOptions& o) {
  const std::string store_path = (fs::path(directory) / "campaign.json").string();
  const std::string fingerprint = campaignFingerprint(spec);
  fs::create_directories(directory);
  const bool exists = fs::exists(store_path);
  if (exists && !o.resume)
    GT_INPUT_ERROR((InputLocation{store_path, 0, 0, "-o"}),
                   "holds a campaign already: continue it with --resume, or give another -o");
  const int batch = spec.batch > 0 ? spec.batch : std::max(1, executor.slots());
  return exists ? CampaignStore::load(store_path, fingerprint)
                : CampaignStore(store_path, fingerprint, batch);
}

}  // namespace graintwin::calibrate::detail
