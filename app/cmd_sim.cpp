// graintwin sim CONFIG.toml -o OUTDIR: runs a configured simulation and writes OUTDIR/result.h5,
// OUTDIR/vtk/, OUTDIR/walls.csv and OUTDIR/summary.json (docs/outputs.md).
#include <unistd.h>

#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "commands.h"
#include "graintwin/core/error.h"
#include "graintwin/sim/config_file.h"
#include "graintwin/sim/output/run_outputs.h"
#include "graintwin/sim/simulation.h"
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

// Steps to the end time, rest, or a stop signal, writing snapshots when due.
sim::RunStop runLoop(sim::Simulation& s, sim::RunOutputs& outputs, const StopSignal& stop,
                     ProgressLine& progress) {
  const double end = s.def().end_time;
  const bool rest = s.def().rest_kinetic_energy > 0;
  while (s.time() + 0.5 * s.dt() < end) {
    if (stop.requested()) return sim::RunStop::interrupted;
    s.step();
    if (outputs.snapshotDue(s)) outputs.snapshot(s);
    progress.update(s.time(), s.stepCount());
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
  std::cerr << "sim: " << s.message << "; " << s.steps << " steps in " << s.wall_time << " s\n"
            << "sim: wrote " << o.path("result.h5") << " (" << o.snapshots() << " snapshots), "
            << o.path("walls.csv") << ", " << o.path("summary.json") << ", " << o.path("vtk/")
            << "\n";
}

void runSim(const SimOptions& options) {
  StopSignal stop;  // from here on, Ctrl-C waits for the loop to stop cleanly
  sim::SimulationConfig config = sim::loadSimulationConfig(options.config, options.overrides);
  if (options.threads >= 0) config.def.threads = options.threads;
  sim::Simulation s = makeSimulation(config);
  describeStart(s);
  sim::RunOutputs outputs(options.output, s, {options.config, config.text}, {options.vtk});
  outputs.snapshot(s);  // the first state, always
  ProgressLine progress(std::cerr, ::isatty(STDERR_FILENO) == 1, s.def().end_time);
  sim::RunStop how = sim::RunStop::end_time;
  try {
    how = runLoop(s, outputs, stop, progress);
  } catch (const SimulationError& e) {
    progress.finish(s.time(), s.stepCount());
    sim::RunSummary summary = sim::summarize(s, progress.elapsedSeconds(), sim::RunStop::error, 0);
    summary.config_file = options.config;
    summary.message = e.what();
    outputs.abandon(summary);
    throw;
  }
  progress.finish(s.time(), s.stepCount());
  outputs.snapshot(s);  // the last state, always
  sim::RunSummary summary = sim::summarize(s, progress.elapsedSeconds(), how, 0);
  summary.config_file = options.config;
  summary.message = stopMessage(s, how, stop);
  outputs.finish(s, summary);
  summary.snapshots = outputs.snapshots();
  reportOutputs(outputs, summary);
  if (how == sim::RunStop::interrupted)
    throw RunInterrupted(summary.message + "; the outputs in " + options.output +
                         " are complete up to there");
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
