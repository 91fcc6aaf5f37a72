// graintwin sim CONFIG.toml -o OUTDIR: runs a configured simulation and writes OUTDIR/result.h5,
// OUTDIR/vtk/, OUTDIR/walls.csv and OUTDIR/summary.json (docs/outputs.md); checkpoints to
// OUTDIR/checkpoint.bin and resumes from there (docs/checkpoints.md).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "commands.h"
#include "graintwin/core/error.h"
#include "graintwin/core/state_hash.h"
#include "graintwin/sim/config_file.h"
#include "graintwin/sim/output/run_outputs.h"
#include "graintwin/sim/simulation.h"
#include "output_directory.h"
#include "progress_line.h"
#include "rig_command.h"
#include "stop_signal.h"

namespace graintwin::app {

namespace {

struct SimOptions {
  std::string config;                  // CONFIG.toml
  std::string output;                  // OUTDIR
  std::vector<std::string> overrides;  // --set key=value
  int threads = -1;                    // --threads; -1: as configured
  bool vtk = true;                     // --no-vtk clears it
  double checkpoint_every = 60;        // --checkpoint-every-s: wall-clock s; 0: no checkpoints
  bool resume = false;                 // --resume: continue from OUTDIR/checkpoint.bin
  std::string material;                // --material: CONFIG is a rig (rig_command.h)
};

// A run stopped by SIGINT/SIGTERM: exit code 1 with where it stopped (outputs are complete).
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

sim::Simulation makeSimulation(const sim::SimulationConfig& config) {
  try {
    return sim::Simulation(config.def);
  } catch (const InputError& e) {
    throw sim::locateInConfig(e, config.root);
  }
}

void describeStart(const sim::Simulation& s) {
  for (const auto& w : s.timeStepAdvice().warnings) std::cerr << "warning: " << w << "\n";
  std::cerr << "sim: " << s.particles().size() << " particles, " << s.walls().size()
            << " walls, dt = " << s.dt() << " s (suggested " << s.timeStepAdvice().suggested_dt
            << " s), " << s.threads() << " threads, until t = " << s.def().end_time << " s\n";
}

// What identifies the configuration of a checkpoint: the config text and the --set overrides
// (not --threads: the engine's results do not depend on the thread count).
std::string configFingerprint(const sim::SimulationConfig& config,
                              const std::vector<std::string>& overrides) {
  StateHash h;
  h.addBytes(config.text.data(), config.text.size());
  for (const auto& o : overrides) {
    h.addBytes("\n--set ", 7);
    h.addBytes(o.data(), o.size());
  }
  return "graintwin sim config " + h.hex() + " (" + std::to_string(config.text.size()) +
         " bytes, " + std::to_string(overrides.size()) + " overrides)";
}

// Checkpoints every `every_s` of wall-clock time (0: none) and on request.
class Checkpoints {
 public:
  explicit Checkpoints(double every_s) : every_(every_s), last_(Clock::now()) {}
  bool enabled() const { return every_ > 0; }
  bool due() const {
    return enabled() && std::chrono::duration<double>(Clock::now() - last_).count() >= every_;
  }
  void write(sim::Simulation& s, sim::RunOutputs& outputs, ProgressLine& progress,
             const char* why) {
    last_ = Clock::now();
    if (s.stepCount() == last_step_) return;
    outputs.checkpoint(s);
    last_step_ = s.stepCount();
    std::ostringstream m;
    m << "sim: checkpoint (" << why << ") at t = " << s.time() << " s, step " << s.stepCount()
      << " -> " << outputs.path(sim::kCheckpointFile);
    progress.note(m.str());
  }

 private:
  using Clock = std::chrono::steady_clock;
  double every_;
  Clock::time_point last_;
  std::int64_t last_step_ = -1;
};

// Steps to the end time, rest, or a stop signal, writing snapshots and checkpoints when due.
sim::RunStop runLoop(sim::Simulation& s, sim::RunOutputs& outputs, const StopSignal& stop,
                     ProgressLine& progress, Checkpoints& checkpoints) {
  const double end = s.def().end_time;
  const bool rest = s.def().rest_kinetic_energy > 0;
  while (s.time() + 0.5 * s.dt() < end) {
    if (stop.requested()) return sim::RunStop::interrupted;
    s.step();
    if (outputs.snapshotDue(s)) outputs.snapshot(s);
    progress.update(s.time(), s.stepCount());
    if (checkpoints.due()) checkpoints.write(s, outputs, progress, "periodic");
    if (rest && s.stepCount() % 100 == 0 && s.atRest()) return sim::RunStop::rest;
  }
  return sim::RunStop::end_time;
}

std::string stopMessage(const sim::Simulation& s, sim::RunStop how, const StopSignal& stop) {
  std::ostringstream m;
  m << "t = " << s.time() << " s, step " << s.stepCount();
  if (how == sim::RunStop::interrupted) {
    m << " (end time " << s.def().end_time << " s)";
    return "interrupted by " + std::string(stop.name()) + " at " + m.str();
  }
  if (how == sim::RunStop::rest) return "at rest at " + m.str();
  return "reached the end time at " + m.str();
}

void reportOutputs(const sim::RunOutputs& o, const sim::RunSummary& s) {
  std::cerr << "sim: " << s.message << "; "
            << s.steps - std::max<std::int64_t>(s.resumed_from_step, 0) << " steps in "
            << s.wall_time << " s" << (s.resumed_from_step >= 0 ? " since resuming" : "") << "\n"
            << "sim: wrote " << o.path("result.h5") << " (" << o.snapshots() << " snapshots), "
            << o.path("walls.csv") << ", " << o.path("summary.json") << ", " << o.path("vtk/")
            << "\n";
}

void runSim(const SimOptions& options) {
  // Before the (possibly long) setup: -o must be a directory or creatable as one, not in use
  // by another run (held until the end), and a checkpoint there a file.
  const OutputFolderLock lock = lockOutputFolder(options.output, "-o");
  const std::string checkpoint = options.output + "/" + sim::kCheckpointFile;
  {
    std::error_code ec;
    if (std::filesystem::exists(checkpoint, ec) &&
        !std::filesystem::is_regular_file(checkpoint, ec))
      GT_INPUT_ERROR((InputLocation{checkpoint, 0, 0, options.resume ? "--resume" : "-o"}),
                     "exists but is not a checkpoint file (a directory?); move it away");
  }
  // Until the outputs exist, Ctrl-C ends the program at once (setup can take long and has
  // nothing to save).
  sim::SimulationConfig config = sim::loadSimulationConfig(options.config, options.overrides);
  if (options.threads >= 0) config.def.threads = options.threads;
  sim::Simulation s = makeSimulation(config);
  const bool resuming = options.resume && std::filesystem::exists(checkpoint);
  if (options.resume && !resuming)
    std::cerr << "sim: --resume: no checkpoint " << checkpoint << "; starting from the beginning\n";
  if (!resuming) {  // a checkpoint of an earlier run would not match these outputs
    // An earlier run's summary.json goes before anything is written (when resuming: once the
    // checkpoint is accepted, so that a refused --resume leaves the interrupted run as it was).
    createOutputDirectory(options.output, "-o");
    std::error_code ec;
    if (std::filesystem::exists(checkpoint, ec))
      std::cerr << "sim: starting afresh: removing the checkpoint of an earlier run, " << checkpoint
                << " (pass --resume to continue from it)\n";
    std::filesystem::remove(checkpoint, ec);
    std::filesystem::remove(options.output + "/" + sim::kJournalFile, ec);
  }
  describeStart(s);
  StopSignal stop;  // from here on, Ctrl-C waits for the loop to stop cleanly
  Checkpoints checkpoints(options.checkpoint_every);
  // A resumed run keeps its journal even without further checkpoints, for the next resume.
  const bool journal = checkpoints.enabled() || resuming;
  sim::RunOutputs outputs(options.output, s, {options.config, config.text}, {options.vtk});
  if (journal) outputs.enableCheckpoints(configFingerprint(config, options.overrides));
  if (resuming) {
    outputs.resume(s);
    removeEarlierRunMarkers(options.output);
    std::cerr << "sim: resumed from " << checkpoint << " at t = " << s.time() << " s, step "
              << s.stepCount() << " (" << outputs.snapshots() << " earlier snapshots kept)\n";
  } else {
    outputs.snapshot(s);  // the first state, always
  }
  ProgressLine progress(std::cerr, ::isatty(STDERR_FILENO) == 1, s.def().end_time);
  if (resuming) progress.resumedAt(s.time(), s.stepCount());
  sim::RunStop how = sim::RunStop::end_time;
  auto abandon = [&](const std::string& message) {
    progress.finish(s.time(), s.stepCount());
    sim::RunSummary summary = sim::summarize(s, progress.elapsedSeconds(), sim::RunStop::error, 0);
    summary.config_file = options.config;
    summary.message = message;
    outputs.abandon(summary);
  };
  try {
    how = runLoop(s, outputs, stop, progress, checkpoints);
  } catch (const SimulationError& e) {
    abandon(e.what());
    throw;
  } catch (const InputError& e) {  // found only at run time (a pour that does not fit)
    const InputError located = sim::locateInConfig(e, config.root);
    abandon(located.what());
    throw located;
  }
  progress.finish(s.time(), s.stepCount());
  // Before the last snapshot, which a resumed run would not have at this step.
  if (how == sim::RunStop::interrupted && checkpoints.enabled())
    checkpoints.write(s, outputs, progress, stop.name());
  outputs.snapshot(s);  // the last state, always
  sim::RunSummary summary = sim::summarize(s, progress.elapsedSeconds(), how, 0);
  summary.config_file = options.config;
  summary.message = stopMessage(s, how, stop);
  outputs.finish(s, summary);
  summary.snapshots = outputs.snapshots();
  reportOutputs(outputs, summary);
  if (how != sim::RunStop::interrupted) {
    // A pour short of its count is no error (the run is valid), but must not go unnoticed.
    for (const auto& line : sim::pourShortfalls(summary)) std::cerr << "warning: " << line << "\n";
    outputs.removeCheckpoint();  // complete: nothing to resume
    return;
  }
  const bool resumable = std::filesystem::exists(checkpoint);
  throw RunInterrupted(summary.message + "; the outputs in " + options.output +
                       " are complete up to there" +
                       (resumable ? "; continue with --resume (from its checkpoint at step " +
                                        std::to_string(s.stepCount()) + ")"
                                  : std::string()));
}

}  // namespace

void addSimCommand(CLI::App& app) {
  auto options = std::make_shared<SimOptions>();
  auto* cmd = app.add_subcommand(
      "sim",
      "Run a DEM simulation configured in a TOML file (docs/config.md) and write OUTDIR/result.h5, "
      "OUTDIR/vtk/ (ParaView), OUTDIR/walls.csv and OUTDIR/summary.json (docs/outputs.md)");
  cmd->add_option("config", options->config, "simulation config (TOML)")->required();
  cmd->add_option("-o,--output", options->output, "output directory (created if missing)")
      ->required();
  cmd->add_option(
         "--set", options->overrides,
         "override a config value, key=value (dotted key, e.g. simulation.end_time_s=0.1); "
         "repeatable")
      ->allow_extra_args(false);
  cmd->add_option("--threads", options->threads, "OpenMP threads (0: all; default: the config's)")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("!--no-vtk", options->vtk, "do not write OUTDIR/vtk/");
  cmd->add_option("--checkpoint-every-s", options->checkpoint_every,
                  "wall-clock seconds between checkpoints to OUTDIR/checkpoint.bin (also written "
                  "on SIGINT/SIGTERM); 0: none (docs/checkpoints.md)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--resume", options->resume,
                "continue from OUTDIR/checkpoint.bin (same config and --set values); without "
                "one, start from the beginning");
  cmd->add_option(
      "--material", options->material,
      "material file (datasets/materials): CONFIG is then a rig (datasets/rigs, docs/rigs.md)");
  cmd->callback([options] {
    if (options->material.empty()) return runSim(*options);
    runRig({options->config, options->material, options->output, options->overrides,
            options->threads, options->vtk});
  });
}

}  // namespace graintwin::app
