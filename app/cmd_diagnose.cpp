// `graintwin diagnose` (docs/diagnose.md): where the calibrated model and the recordings
// disagree, which physical effect is missing, and the model with it added and calibrated.
//   graintwin diagnose RECORDING [RECORDING ...] --material MODEL.toml [--param KEY=LO:HI ...]
//       [--budget 120] [--candidates 3] [--rounds 2] [--jobs N] -o DIAG_DIR
//   graintwin diagnose --resume DIAG_DIR
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.h"
#include "graintwin/calibrate/campaign.h"
#include "graintwin/calibrate/recording_check.h"
#include "graintwin/calibrate/run_executor.h"
#include "graintwin/core/atomic_file.h"
#include "graintwin/core/config.h"
#include "graintwin/core/error.h"
#include "graintwin/diagnose/diagnosis.h"
#include "graintwin/diagnose/diagnosis_outputs.h"
#include "graintwin/sim/rigs/material_set.h"
#include "output_directory.h"
#include "stop_signal.h"

namespace graintwin::app {

namespace {

namespace fs = std::filesystem;
using namespace graintwin::diagnose;

// The model's campaign is bound to the options directly; the diagnosis' own numbers beside it.
struct DiagnoseArgs {
  calibrate::CampaignSpec model;  // recordings, material, --set, --rig..., seed (paths as given)
  std::vector<std::string> params;
  int budget = 120, candidates = 3, rounds = 2;
  double alpha = 0.01;
  int jobs = 0, threads = 0;
  std::string output, resume;
  DiagnoseArgs() { model.replicates = 2; }
};

constexpr const char* kSpecFile = "diagnose.toml";
constexpr const char* kBaselineSpec = "baseline/campaign.toml";

std::string absolutePathOf(const std::string& p) {
  return p.empty() ? p : fs::absolute(p).lexically_normal().string();
}

// With no --param, the model's own strength of its piles: its rolling friction, or (rolling
// model "none") its sliding friction.
std::vector<calibrate::ParameterRange> defaultParameters(const std::string& material) {
  const auto m = sim::rigs::readMaterialSet(ConfigTable::fromFile(material));
  if (m.rolling_model != sim::RollingModelKind::none)
    return {{"particle_particle.rolling_friction", 0.02, 0.5, false, "default"}};
  return {{"particle_particle.static_friction", 0.2, 1.0, false, "default"}};
}

DiagnosisSpec specFromArguments(const DiagnoseArgs& a) {
  DiagnosisSpec d;
  d.model = a.model;
  calibrate::CampaignSpec& s = d.model;
  s.source = "command line";
  if (s.material.empty())
    GT_INPUT_ERROR((InputLocation{"command line", 0, 0, "--material"}),
                   "give the model (--material MODEL.toml)");
  for (auto& r : s.recordings) r = absolutePathOf(r);
  for (std::string* path : {&s.material, &s.rig, &s.rigs_dir, &s.tolerances})
    *path = absolutePathOf(*path);
  for (size_t k = 0; k < a.params.size(); ++k)
    s.parameters.push_back(
        calibrate::parseParameterArgument(a.params[k], "--param " + std::to_string(k + 1)));
  if (s.parameters.empty()) s.parameters = defaultParameters(s.material);
  d.budget = a.budget;
  d.candidates = a.candidates;
  d.rounds = a.rounds;
  d.alpha = a.alpha;
  s.budget = campaignShare(d);
  return d;
}

DiagnosisSpec resumedSpec(const std::string& dir) {
  const std::string spec_path = (fs::path(dir) / kSpecFile).string();
  if (!fs::is_regular_file(spec_path))
    GT_INPUT_ERROR((InputLocation{spec_path, 0, 0, "--resume"}),
                   "no diagnosis here (diagnose.toml is missing)");
  DiagnosisSpec d;
  d.model = calibrate::loadCampaignFile((fs::path(dir) / kBaselineSpec).string());
  readDiagnosisFile(spec_path, d);
  return d;
}

int cores() {
  return std::max(1u, std::thread::hardware_concurrency());
}

void printResult(const DiagnosisResult& r, const std::string& dir) {
  std::cout << "diagnosis (" << r.simulations << " simulations, " << r.twin_simulations
            << " twins): " << r.verdict << "\n  " << r.verdict_text << "\n  gap " << r.gap_before
            << " -> " << r.gap_after << " (" << 100 * gapShrink(r)
            << " % smaller)\nmaterial: " << dir << "/material.toml\nreport: " << dir
            << "/report.html\ndiagnosis: " << dir << "/diagnosis.json\n";
}

void runDiagnose(const DiagnoseArgs& a) {
  const bool resume = !a.resume.empty();
  const std::string dir = resume ? a.resume : a.output;
  if (resume && (!a.model.recordings.empty() || !a.output.empty()))
    GT_INPUT_ERROR((InputLocation{"command line", 0, 0, "--resume"}),
                   "--resume DIAG_DIR continues a diagnosis as it was written: give nothing else");
  if (!resume && a.model.recordings.empty())
    GT_INPUT_ERROR((InputLocation{"command line", 0, 0, "RECORDING"}),
                   "give the recordings and -o DIAG_DIR, or --resume DIAG_DIR");
  if (!resume && dir.empty())
    GT_INPUT_ERROR((InputLocation{"command line", 0, 0, "-o"}), "give -o DIAG_DIR");
  const DiagnosisSpec spec = resume ? resumedSpec(dir) : specFromArguments(a);
  checkDiagnosisSpec(spec);
  calibrate::CampaignSpec check = spec.model;
  check.budget = campaignShare(spec);
  calibrate::checkRecordings(check);
  if (!resume && fs::exists(fs::path(dir) / kSpecFile))
    GT_INPUT_ERROR(
        (InputLocation{dir, 0, 0, "-o"}),
        "holds a diagnosis already: continue it with --resume " + dir + ", or give another -o");
  // Every refusal is above: only now do an earlier end's outputs go.
  const OutputFolderLock lock = lockOutputFolder(dir, resume ? "--resume" : "-o");
  removeEarlierRunMarkers(dir);
  for (const char* name : {"material.toml", "diagnosis.json", "report.html"})
    fs::remove(fs::path(dir) / name);
  if (!resume) writeFileAtomically((fs::path(dir) / kSpecFile).string(), diagnosisFileText(spec));
  const int jobs = a.jobs > 0 ? a.jobs : cores();
  const int threads = a.threads > 0 ? a.threads : std::max(1, cores() / jobs);
  auto executor = calibrate::makeLocalExecutor(jobs, calibrate::selfExecutable());
  StopSignal stop;
  DiagnosisOptions o;
  o.resume = resume;
  o.threads_per_run = threads;
  o.stop = [&] { return stop.requested(); };
  o.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  std::cerr << "diagnose: " << spec.model.recordings.size() << " recordings, model "
            << spec.model.material << ", budget " << spec.budget << " simulations, " << jobs
            << " at once x " << threads << " threads -> " << dir << "\n";
  const DiagnosisResult r = runDiagnosis(spec, dir, *executor, o);
  if (r.stopped)
    throw Error("diagnose: stopped by " + std::string(stop.name()) +
                    "; finished runs are kept: continue with graintwin diagnose --resume " + dir,
                GT_CODE_LOCATION);
  writeFileAtomically((fs::path(dir) / "material.toml").string(), diagnosisMaterialToml(r, dir));
  writeFileAtomically((fs::path(dir) / "diagnosis.json").string(), diagnosisJson(spec, r));
  writeFileAtomically((fs::path(dir) / "report.html").string(), diagnosisReportHtml(spec, r, dir));
  printResult(r, dir);
}

}  // namespace

void addDiagnoseCommand(CLI::App& app) {
  auto a = std::make_shared<DiagnoseArgs>();
  auto* c = app.add_subcommand(
      "diagnose",
      "where the calibrated model and the recordings disagree, the missing physical effect, "
      "and the model with it added (DIAG_DIR/material.toml, diagnosis.json, report.html; "
      "docs/diagnose.md)");
  c->add_option("RECORDING", a->model.recordings,
                "recordings the twin takes (folders, .h5 records)");
  c->add_option("--material", a->model.material, "the model (TOML)")->check(CLI::ExistingFile);
  c->add_option("--param", a->params,
                "a free parameter of the model KEY=LO:HI[:log] (default: its rolling friction, "
                "or its sliding friction when it has no rolling model); repeatable");
  c->add_option("--set", a->model.fixed, "a fixed override for every run (key=value); repeatable");
  c->add_option("--rig", a->model.rig, "rig description for every recording")
      ->check(CLI::ExistingFile);
  c->add_option("--rigs-dir", a->model.rigs_dir, "where rig descriptions are looked up");
  c->add_option("--tolerances", a->model.tolerances, "the twin's tolerances (TOML)")
      ->check(CLI::ExistingFile);
  c->add_option(
       "--budget", a->budget,
       "simulations in all (the baseline and each candidate get budget / (1 + candidates))")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  c->add_option("--candidates", a->candidates, "plausible effects calibrated per round")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  c->add_option("--rounds", a->rounds, "effects added at most, one per round")
      ->capture_default_str()
      ->check(CLI::Range(1, 4));
  c->add_option("--alpha", a->alpha, "the adequacy test's level (p below it: something is missing)")
      ->capture_default_str();
  c->add_option("--start-runs", a->model.start_runs,
                "the baseline's start design (0: calibrate's rule)")
      ->check(CLI::Range(0, 100000));
  c->add_option("--replicates", a->model.replicates,
                "extra seeds per campaign for the run-to-run scatter")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  c->add_option("--jobs", a->jobs, "simulations at once (default: the cores)")
      ->check(CLI::Range(1, 1024));
  c->add_option("--threads", a->threads, "threads per simulation (default: cores / jobs)")
      ->check(CLI::Range(1, 1024));
  c->add_option("--batch", a->model.batch, "parameter sets proposed together (default: --jobs)")
      ->check(CLI::Range(1, 1024));
  c->add_option("--seed", a->model.seed, "seed of the proposals and the runs")
      ->capture_default_str();
  c->add_option("-o,--output", a->output, "DIAG_DIR");
  c->add_option("--resume", a->resume, "continue the diagnosis in DIAG_DIR");
  c->callback([a] { runDiagnose(*a); });
}

}  // namespace graintwin::app
