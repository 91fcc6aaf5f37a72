// `graintwin calibrate` (docs/calibrate.md): DEM parameters from one or several recordings.
//   graintwin calibrate RECORDING [RECORDING ...] --material START.toml --param KEY=LO:HI[:log]
//       [--param ...] [--set KEY=VALUE ...] [--budget 40] [--jobs N] [--seed S] -o CALIB_DIR
//   graintwin calibrate CAMPAIGN.toml -o CALIB_DIR
//   graintwin calibrate --sensitivity RECORDING ... --material M --param ... -o DIR
//   graintwin calibrate --resume CALIB_DIR
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.h"
#include "graintwin/calibrate/campaign.h"
#include "graintwin/calibrate/campaign_outputs.h"
#include "graintwin/calibrate/mpi_executor.h"
#include "graintwin/calibrate/recording_check.h"
#include "graintwin/calibrate/run_executor.h"
#include "graintwin/calibrate/sensitivity_study.h"
#include "graintwin/calibrate/twin_observables.h"
#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"
#include "graintwin/sim/output/run_outputs.h"
#include "output_directory.h"
#include "stop_signal.h"

namespace graintwin::app {

namespace {

namespace fs = std::filesystem;
using namespace graintwin::calibrate;

struct CalibrateArgs {
  std::vector<std::string> inputs;  // recordings, or one CAMPAIGN.toml
  std::string material;
  std::vector<std::string> params, fixed;
  std::string rig, rigs_dir, tolerances;
  int budget = 40, jobs = 0, threads = 0, start_runs = 0, replicates = 3, batch = 0;
  std::uint64_t seed = 1;
  std::string output, resume;
  bool mpi = false;  // --mpi: under mpirun, rank 0 proposes, the others simulate
  bool sensitivity = false;  // --sensitivity: measure the effects instead of calibrating
};

constexpr const char* kSpecFile = "campaign.toml";

std::string absolutePath(const std::string& p) {
  return p.empty() ? p : fs::absolute(p).lexically_normal().string();
}

CampaignSpec specFromArguments(const CalibrateArgs& a) {
  if (a.inputs.size() == 1 && fs::path(a.inputs[0]).extension() == ".toml" &&
      fs::is_regular_file(a.inputs[0])) {
    if (!a.params.empty() || !a.material.empty())
      GT_INPUT_ERROR((InputLocation{a.inputs[0], 0, 0, "--param"}),
                     "a campaign file holds the material and parameters: give no --material "
                     "or --param with it");
    CampaignSpec s = loadCampaignFile(a.inputs[0]);
    if (a.sensitivity) s.mode = CampaignMode::sensitivity;
    return s;
  }
  CampaignSpec s;
  s.source = "command line";
  if (a.sensitivity) s.mode = CampaignMode::sensitivity;
  for (const auto& r : a.inputs) s.recordings.push_back(absolutePath(r));
  if (a.material.empty())
    GT_INPUT_ERROR((InputLocation{"command line", 0, 0, "--material"}),
                   "give the start material (--material START.toml)");
  s.material = absolutePath(a.material);
  for (size_t k = 0; k < a.params.size(); ++k)
    s.parameters.push_back(parseParameterArgument(a.params[k], "--param " + std::to_string(k + 1)));
  s.fixed = a.fixed;
  s.rig = absolutePath(a.rig);
  s.rigs_dir = absolutePath(a.rigs_dir);
  s.tolerances = absolutePath(a.tolerances);
  s.budget = a.budget;
  s.jobs = a.jobs;
  s.threads = a.threads;
  s.start_runs = a.start_runs;
  s.replicates = a.replicates;
  s.batch = a.batch;
  s.seed = a.seed;
  return s;
}

int coreCount() { return std::max(1u, std::thread::hardware_concurrency()); }

// The twins of the start and the calibrated material, one per recording, into CALIB_DIR/twins/.
TwinLinks verificationTwins(const CampaignSpec& spec, const CampaignResult& r,
                            const std::string& dir, RunExecutor& executor, int threads,
                            StopSignal& stop) {
  TwinLinks links;
  const auto names = recordingNames(spec.recordings);
  std::vector<SimulationTask> tasks;
  const std::string calibrated = (fs::path(dir) / "material.toml").string();
  for (size_t k = 0; k < spec.recordings.size(); ++k)
    for (int after = 0; after < 2; ++after) {
      SimulationTask t;
      t.recording = k;
      t.output = (fs::path(dir) / "twins" / (names[k] + (after ? "-calibrated" : "-start"))).string();
      t.arguments = {"twin", spec.recordings[k], "--material", after ? calibrated : spec.material};
      // The calibrated material holds the fixed material keys; rig keys, fixed or calibrated,
      // stay --set, as in the campaign's runs.
      for (const auto& f : after ? nonMaterialOverrides(spec.fixed) : spec.fixed)
        t.arguments.insert(t.arguments.end(), {"--set", f});
      if (after)
        for (const auto& f : calibratedRigOverrides(spec, r))
          t.arguments.insert(t.arguments.end(), {"--set", f});
      if (!spec.rig.empty()) t.arguments.insert(t.arguments.end(), {"--rig", spec.rig});
      if (!spec.rigs_dir.empty()) t.arguments.insert(t.arguments.end(), {"--rigs-dir", spec.rigs_dir});
      if (!spec.tolerances.empty())
        t.arguments.insert(t.arguments.end(), {"--tolerances", spec.tolerances});
      t.arguments.insert(t.arguments.end(), {"--replicates", "1", "--threads",
                                             std::to_string(threads), "-o", t.output});
      tasks.push_back(t);
      (after ? links.after : links.before)
          .push_back(fs::relative(t.output + "/report.html", dir).string());
    }
  links.before_values.resize(spec.recordings.size());
  links.after_values.resize(spec.recordings.size());
  links.before_curves.resize(spec.recordings.size());
  links.after_curves.resize(spec.recordings.size());
  executor.run(
      tasks,
      [&](const SimulationTask& t, const TaskOutcome& o) {
        const bool after = t.output.size() > 11 &&
                           t.output.compare(t.output.size() - 11, 11, "-calibrated") == 0;
        auto& values = after ? links.after_values : links.before_values;
        if (o.exit_code != 0) {
          std::cerr << "calibrate: warning: the twin " << t.output << " failed (" << o.log_path
                    << ")\n";
          return;
        }
        values[t.recording] = readTwinObservables(t.output + "/metrics.json",
                                                  spec.recordings[t.recording]);
        (after ? links.after_curves : links.before_curves)[t.recording] =
            readTwinCurves(t.output + "/metrics.json");
      },
      [&] { return stop.requested(); });
  return links;
}

void printSensitivity(const CampaignSpec& spec, const SensitivityResult& r,
                      const std::string& dir) {
  std::cout << "sensitivity (" << r.simulations << " simulations):\n";
  for (const auto& e : r.effects)
    std::cout << "  " << observableQuantity(e.observable) << " vs " << spec.parameters[e.parameter].key << ": "
              << e.change << " " << e.unit << " (95 % " << e.change_lo95 << " to "
              << e.change_hi95 << ")" << (e.moves ? "" : ", not distinguishable from 0") << "\n";
  for (const auto& t : r.trends)
    std::cout << "  seed trend " << t.number << ": " << t.status << "\n";
  std::cout << "report: " << dir << "/report.html\nsensitivity: " << dir
            << "/sensitivity.json\n";
}

// A stopped campaign or study says how to go on (exit 1).
void requireNotStopped(bool stopped, const std::string& dir, const StopSignal& stop) {
  if (stopped)
    throw Error("calibrate: stopped by " + std::string(stop.name()) +
                    "; finished runs are kept: continue with graintwin calibrate --resume " + dir,
                GT_CODE_LOCATION);
}

// The study's outputs, once it has ended.
void finishSensitivity(const CampaignSpec& spec, const SensitivityResult& r,
                       const std::string& dir, const StopSignal& stop) {
  requireNotStopped(r.stopped, dir, stop);
  writeFileAtomically((fs::path(dir) / "sensitivity.json").string(), sensitivityJson(spec, r));
  writeFileAtomically((fs::path(dir) / "report.html").string(), sensitivityReportHtml(spec, r));
  printSensitivity(spec, r, dir);
}

void printResult(const CampaignSpec& spec, const CampaignResult& r, const std::string& dir) {
  std::cout << "calibration (" << r.simulations << " simulations, ended: " << r.end_reason
            << "):\n";
  for (size_t k = 0; k < spec.parameters.size(); ++k) {
    const auto& e = r.posterior.parameters[k];
    std::cout << "  " << spec.parameters[k].key << " = " << e.median << "  (95 % interval "
              << e.lo95 << " to " << e.hi95 << ")\n";
  }
  for (const auto& v : r.verdicts) std::cout << "  not identified: " << v.text << "\n";
  std::cout << "material: " << dir << "/material.toml\nreport: " << dir
            << "/report.html\ncalibration: " << dir << "/calibration.json\n";
}

// MPI_Finalize however rank 0's campaign ends (its executor, destroyed first, has told the
// workers to stop).
struct MpiSession {
  int rank = 0, size = 1;
  bool on = false;
  explicit MpiSession(bool mpi) : on(mpi) {
    if (on) rank = mpiStart(size);
  }
  ~MpiSession() {
    if (on) mpiFinish();
  }
};

void runCalibrate(const CalibrateArgs& a) {
  MpiSession mpi(a.mpi);
  if (mpi.rank != 0) return runMpiWorker(selfExecutable());
  // Made first, so that a refused campaign still releases the MPI workers.
  std::unique_ptr<RunExecutor> mpi_executor;
  if (mpi.on) mpi_executor = makeMpiExecutor(mpi.size, selfExecutable());
  const bool resume = !a.resume.empty();
  const std::string dir = resume ? a.resume : a.output;
  if (resume && (!a.inputs.empty() || !a.output.empty()))
    GT_INPUT_ERROR((InputLocation{"command line", 0, 0, "--resume"}),
                   "--resume CALIB_DIR continues a campaign as it was written: give nothing else");
  if (!resume && a.inputs.empty())
    GT_INPUT_ERROR((InputLocation{"command line", 0, 0, "RECORDING"}),
                   "give the recordings (or a campaign file) and -o CALIB_DIR, or --resume CALIB_DIR");
  if (!resume && dir.empty())
    GT_INPUT_ERROR((InputLocation{"command line", 0, 0, "-o"}), "give -o CALIB_DIR");
  const std::string spec_path = (fs::path(dir) / kSpecFile).string();
  if (resume && !fs::is_regular_file(spec_path))
    GT_INPUT_ERROR((InputLocation{spec_path, 0, 0, "--resume"}),
                   "no campaign here (campaign.toml is missing)");
  CampaignSpec spec = resume ? loadCampaignFile(spec_path) : specFromArguments(a);
  checkCampaignSpec(spec);
  checkRecordings(spec);
  if (!resume && fs::exists(fs::path(dir) / "campaign.json"))
    GT_INPUT_ERROR((InputLocation{dir, 0, 0, "-o"}),
                   "holds a campaign already: continue it with --resume " + dir +
                       ", or give another -o");
  if (mpi.on && a.jobs > 0)
    GT_INPUT_ERROR((InputLocation{"command line", 0, 0, "--jobs"}),
                   "with --mpi the ranks are the jobs (mpirun -np K: K - 1 at once)");
  // One campaign per folder. Every refusal is above: only now do the outputs of an earlier end
  // go, so a campaign stopped midway never leaves a finished one's material.toml beside its
  // runs, and a mistyped command never removes a finished campaign's results.
  const OutputFolderLock lock = lockOutputFolder(dir, resume ? "--resume" : "-o");
  removeEarlierRunMarkers(dir);
  for (const char* name : {"material.toml", "calibration.json", "sensitivity.json"})
    fs::remove(fs::path(dir) / name);
  if (!resume) writeFileAtomically(spec_path, campaignFileText(spec));
  const int jobs = mpi.on ? mpi.size - 1 : a.jobs > 0 ? a.jobs : spec.jobs > 0 ? spec.jobs : coreCount();
  // Under MPI a rank cannot see how many share its node: one thread each unless told.
  const int threads = a.threads > 0   ? a.threads
                      : spec.threads > 0 ? spec.threads
                      : mpi.on           ? 1
                                         : std::max(1, coreCount() / jobs);
  std::unique_ptr<RunExecutor> local;
  if (!mpi.on) local = makeLocalExecutor(jobs, selfExecutable());
  RunExecutor* executor = mpi.on ? mpi_executor.get() : local.get();
  StopSignal stop;
  CampaignOptions o;
  o.resume = resume;
  o.program = selfExecutable();
  o.threads_per_run = threads;
  o.stop = [&] { return stop.requested(); };
  o.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  std::cerr << "calibrate: " << spec.parameters.size() << " parameters, "
            << spec.recordings.size() << " recordings, budget " << spec.budget
            << " simulations, " << jobs << " at once x " << threads << " threads -> " << dir
            << "\n";
  if (spec.mode == CampaignMode::sensitivity)
    return finishSensitivity(spec, runSensitivity(spec, dir, *executor, o), dir, stop);
  const CampaignResult r = runCampaign(spec, dir, *executor, o);
  requireNotStopped(r.stopped, dir, stop);
  writeFileAtomically((fs::path(dir) / "material.toml").string(), calibratedMaterialToml(spec, r));
  writeFileAtomically((fs::path(dir) / "calibration.json").string(), calibrationJson(spec, r));
  const TwinLinks twins = verificationTwins(spec, r, dir, *executor, threads, stop);
  writeFileAtomically((fs::path(dir) / "report.html").string(),
                      calibrationReportHtml(spec, r, twins));
  printResult(spec, r, dir);
}

}  // namespace

void addCalibrateCommand(CLI::App& app) {
  auto a = std::make_shared<CalibrateArgs>();
  auto* c = app.add_subcommand(
      "calibrate",
      "DEM parameters from one or several recordings, with 95 % intervals and identifiability "
      "verdicts (CALIB_DIR/material.toml, calibration.json, report.html; docs/calibrate.md)");
  c->add_option("RECORDING", a->inputs,
                "recordings the twin takes (folders, .h5 records), fitted jointly; or one "
                "CAMPAIGN.toml");
  c->add_option("--material", a->material, "start material (TOML)")->check(CLI::ExistingFile);
  c->add_option("--param", a->params,
                "a free parameter KEY=LO:HI or KEY=LO:HI:log (a key --set accepts); repeatable");
  c->add_option("--set", a->fixed, "a fixed override for every run (key=value); repeatable");
  c->add_option("--rig", a->rig, "rig description for every recording")->check(CLI::ExistingFile);
  c->add_option("--rigs-dir", a->rigs_dir, "where rig descriptions are looked up");
  c->add_option("--tolerances", a->tolerances, "the twin's tolerances (TOML)")
      ->check(CLI::ExistingFile);
  c->add_option("--budget", a->budget, "simulations in all, replicates included")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  c->add_option("--start-runs", a->start_runs,
                "parameter sets of the space-filling start (0: the power of two >= 3 d + 1, at least 4)")
      ->check(CLI::Range(0, 100000));
  c->add_option("--replicates", a->replicates,
                "extra seeds at the best start point, for the run-to-run scatter")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  c->add_option("--jobs", a->jobs, "simulations at once (default: the cores)")
      ->check(CLI::Range(1, 1024));
  c->add_option("--threads", a->threads, "threads per simulation (default: cores / jobs)")
      ->check(CLI::Range(1, 1024));
  c->add_option("--batch", a->batch,
                "parameter sets proposed together (default: --jobs; fixed for the campaign)")
      ->check(CLI::Range(1, 1024));
  c->add_option("--seed", a->seed, "seed of the proposals and the runs")->capture_default_str();
  c->add_option("-o,--output", a->output, "CALIB_DIR");
  c->add_option("--resume", a->resume, "continue the campaign in CALIB_DIR");
  c->add_flag("--sensitivity", a->sensitivity,
              "measure how each parameter moves each observable (the centre and each range's "
              "ends, --replicates seeds each) instead of calibrating; report.html, "
              "sensitivity.json");
  c->add_flag("--mpi", a->mpi,
              "under mpirun -np K: rank 0 proposes and records, ranks 1..K-1 simulate");
  c->callback([a] { runCalibrate(*a); });
}

}  // namespace graintwin::app
