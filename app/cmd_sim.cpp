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
#include "graintwin/sim/run_driver.h"
#include "graintwin/sim/simulation.h"
#include "output_directory.h"
#include "progress_line.h"
#include "rig_command.h"
#include "run_control.h"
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

// The plain config as the driver's one phase: to the end time, or rest (checked every 100
// steps) when configured; `at_rest` is set when it stopped at rest.
sim::RunPhase plainPhase(bool& at_rest) {
  sim::RunPhase p;
  p.name = "run";
  p.end_time = [](const sim::Simulation& s) { return s.def().end_time; };
  p.done = [&at_rest](sim::Simulation& s) {
    at_rest = s.def().rest_kinetic_energy > 0 && s.stepCount() % 100 == 0 && s.atRest();
    return at_rest;
  };
  return p;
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

void reportOutputs(const sim::RunOutputs& o, const sim::RunSummary& s, bool vtk) {
  std::cerr << "sim: " << s.message << "; "
            << s.steps - std::max<std::int64_t>(s.resumed_from_step, 0) << " steps in "
            << s.wall_time << " s" << (s.resumed_from_step >= 0 ? " since resuming" : "") << "\n"
            << "sim: wrote " << o.path("result.h5") << " (" << o.snapshots() << " snapshots), "
            << o.path("walls.csv") << ", " << o.path("summary.json")
            << (vtk ? ", " + o.path("vtk/") : std::string()) << "\n";
}

void runSim(const SimOptions& options) {
  // Before the (possibly long) setup: -o must be a directory or creatable as one, not in use
  // by another run (held until the end), a checkpoint there a file, and --resume needs one.
  const OutputFolderLock lock = lockOutputFolder(options.output, "-o");
  const std::string checkpoint = options.output + "/" + sim::kCheckpointFile;
  checkCheckpointPath(checkpoint, options.resume);
  // Until the outputs exist, Ctrl-C ends the program at once (setup can take long and has
  // nothing to save).
  sim::SimulationConfig config = sim::loadSimulationConfig(options.config, options.overrides);
  if (options.threads >= 0) config.def.threads = options.threads;
  sim::Simulation s = makeSimulation(config);
  if (!options.resume) {  // a checkpoint of an earlier run would not match these outputs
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
  // A resumed run keeps its journal even without further checkpoints, for the next resume.
  const bool journal = options.checkpoint_every > 0 || options.resume;
  sim::RunOutputs outputs(options.output, s, {options.config, config.text}, {options.vtk});
  if (journal) outputs.enableCheckpoints(configFingerprint(config, options.overrides));
  if (!options.resume) outputs.snapshot(s);  // the first state, always
  ProgressLine progress(std::cerr, ::isatty(STDERR_FILENO) == 1, s.def().end_time);
  sim::RunControl control = appRunControl(
      stop, progress, options.checkpoint_every, checkpoint,
      [&](sim::Simulation& sim, const std::string& state) { outputs.checkpoint(sim, state); });
  control.progress_every = 1;
  control.progress = [&](const sim::Simulation& sim, const sim::PhaseProgress&) {
    if (outputs.snapshotDue(sim)) outputs.snapshot(sim);
    progress.update(sim.time(), sim.stepCount());
  };
  bool at_rest = false;
  sim::RunDriver driver({plainPhase(at_rest)});
  if (options.resume) {  // before the run: a refused checkpoint leaves OUTDIR as it was
    std::string state;
    outputs.resume(s, &state);
    driver.restore(state, checkpoint);
    removeEarlierRunMarkers(options.output);
    std::cerr << "sim: resumed from " << checkpoint << " at t = " << s.time() << " s, step "
              << s.stepCount() << " (" << outputs.snapshots() << " earlier snapshots kept)\n";
    progress.resumedAt(s.time(), s.stepCount());
  }
  auto abandon = [&](const std::string& message) {
    progress.finish(s.time(), s.stepCount());
    sim::RunSummary summary = sim::summarize(s, progress.elapsedSeconds(), sim::RunStop::error, 0);
    summary.config_file = options.config;
    summary.message = message;
    outputs.abandon(summary);
  };
  sim::DriverStop stopped = sim::DriverStop::completed;
  try {
    stopped = driver.run(s, control);
  } catch (const SimulationError& e) {
    abandon(e.what());
    throw;
  } catch (const InputError& e) {  // found only at run time (a pour that does not fit)
    const InputError located = sim::locateInConfig(e, config.root);
    abandon(located.what());
    throw located;
  }
  const sim::RunStop how = stopped == sim::DriverStop::interrupted ? sim::RunStop::interrupted
                           : at_rest                               ? sim::RunStop::rest
                                                                   : sim::RunStop::end_time;
  progress.finish(s.time(), s.stepCount());
  outputs.snapshot(s);  // the last state, always (after the checkpoint of a stop)
  sim::RunSummary summary = sim::summarize(s, progress.elapsedSeconds(), how, 0);
  summary.config_file = options.config;
  summary.message = stopMessage(s, how, stop);
  outputs.finish(s, summary);
  summary.snapshots = outputs.snapshots();
  summary.resumed_from_step = outputs.resumedFromStep();
  reportOutputs(outputs, summary, options.vtk);
  if (how != sim::RunStop::interrupted) {
    // A pour short of its count is no error (the run is valid), but must not go unnoticed.
    for (const auto& line : sim::pourShortfalls(summary)) std::cerr << "warning: " << line << "\n";
    outputs.removeCheckpoint();  // complete: nothing to resume
    return;
  }
  throw RunInterrupted(
      interruptedMessage(summary.message, options.output, checkpoint, s.stepCount()));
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
                  "on SIGINT/SIGTERM), plain configs and rigs alike; 0: none "
                  "(docs/checkpoints.md)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--resume", options->resume,
                "continue from OUTDIR/checkpoint.bin (same config, --material and --set "
                "values), plain configs and rigs alike; without one: error (exit 2)");
  cmd->add_option(
      "--material", options->material,
      "material file (datasets/materials): CONFIG is then a rig (datasets/rigs, docs/rigs.md)");
  cmd->callback([options] {
    if (options->material.empty()) return runSim(*options);
    runRig({options->config, options->material, options->output, options->overrides,
            options->threads, options->vtk, options->checkpoint_every, options->resume});
  });
}

}  // namespace graintwin::app
