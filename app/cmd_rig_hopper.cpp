// The hopper form of `graintwin sim RIG --material MATERIAL` (rig_command.h): pour, open the
// gate, discharge, measure; writes OUTDIR/result.h5 (snapshots, walls, /observables with
// force_time), OUTDIR/vtk/, OUTDIR/walls.csv and OUTDIR/summary.json with the observables.md
// keys ("Hopper discharge") at its top level.
#include <unistd.h>

#include <iostream>
#include <memory>

#include "graintwin/core/atomic_file.h"
#include "graintwin/sim/output/csv_writer.h"
#include "graintwin/sim/rigs/hopper_report.h"
#include "graintwin/sim/rigs/hopper_run.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/simulation.h"
#include "output_directory.h"
#include "progress_line.h"
#include "rig_command.h"
#include "rig_outputs.h"

namespace graintwin::app {

namespace {

using namespace sim;
using HopperInputs = rigs::RigInputs<rigs::HopperRigDef>;

nlohmann::json summaryJson(const RunSummary& run, const HopperInputs& in,
                           const rigs::HopperScene& scene, const rigs::HopperOutcome& o) {
  nlohmann::json j = toJson(run);
  j["kind"] = "rig_simulation";
  j["rig_type"] = "hopper";
  j["rig_file"] = in.sources.rig_path;
  j["material_file"] = in.sources.material_path;
  j["rig"] = in.rig.name;
  j["material"] = in.material.particle.name;
  j["overrides"] = in.sources.overrides;
  j["fill_wall_time_s"] = o.fill_wall_time;
  j["discharge_wall_time_s"] = o.discharge_wall_time;
  const nlohmann::json observables = rigs::hopperObservablesJson(o, scene);
  for (const auto& [key, value] : observables.items()) j[key] = value;
  addInputWarnings(j, in.sources.warnings);
  return j;
}

// Progress: one line for the fill (to its time limit), one for the discharge (to its limit).
class HopperProgress {
 public:
  HopperProgress(const rigs::HopperRigDef& rig, SnapshotRecorder& rec)
      : rig_(rig),
        rec_(rec),
        terminal_(::isatty(STDERR_FILENO) == 1),
        fill_(std::cerr, terminal_, rig.fill_time_limit) {}
  void operator()(const Simulation& s, rigs::HopperPhase phase) {
    rec_.offer(s, false);
    if (phase == rigs::HopperPhase::fill) return fill_.update(s.time(), s.stepCount());
    if (!discharge_) {
      fill_.finish(s.time(), s.stepCount());
      fill_.note("gate opens at t = " + std::to_string(s.time()) + " s");
      discharge_ = std::make_unique<ProgressLine>(std::cerr, terminal_,
                                                  s.time() + rig_.discharge_time_limit);
      first_step_ = s.stepCount();
    }
    discharge_->update(s.time(), s.stepCount() - first_step_);
  }
  void finish(const Simulation& s) {
    if (discharge_) discharge_->finish(s.time(), s.stepCount() - first_step_);
  }

 private:
  const rigs::HopperRigDef& rig_;
  SnapshotRecorder& rec_;
  bool terminal_;
  ProgressLine fill_;
  std::unique_ptr<ProgressLine> discharge_;
  std::int64_t first_step_ = 0;  // the discharge line counts its own steps
};

}  // namespace

void runHopperRig(const RigRunOptions& options) {
  HopperInputs in =
      rigs::loadRigInputs(options.rig, options.material, options.overrides, rigs::readHopperRig);
  printInputWarnings(in.sources.warnings);
  if (options.threads >= 0) in.rig.threads = options.threads;
  const rigs::HopperScene scene = rigs::buildHopperScene(in.rig, in.material);
  createOutputDirectory(options.output);
  std::cerr << "rig: " << in.rig.name << " with " << in.material.particle.name << ": pouring "
            << scene.fill_count << (in.material.shapes.empty() ? " spheres" : " clumps")
            << ", dt = " << scene.def.dt << " s, platform sampled at " << in.rig.sampling_rate
            << " Hz\n";
  SnapshotRecorder rec(options.output, options.vtk, in.rig.snapshot_interval);
  HopperProgress progress(in.rig, rec);
  rigs::HopperObserver observer;
  observer.progress = [&](const Simulation& s, rigs::HopperPhase phase) { progress(s, phase); };
  std::unique_ptr<Simulation> final_state;
  const rigs::HopperOutcome o = rigs::runHopper(scene, in.rig, observer, &final_state);
  progress.finish(*final_state);
  rec.offer(*final_state, true);
  RunSummary run =
      summarize(*final_state, o.fill_wall_time + o.discharge_wall_time,
                o.discharge_ended ? RunStop::rest : RunStop::end_time, rec.stored().size());
  run.config_file = options.rig;
  run.message = "gate opened at t = " + std::to_string(o.gate_time) + " s" +
                (o.fill_at_rest ? " (fill at rest)" : " (fill time limit)") + ", " +
                (o.discharge_ended ? "discharge ended" : "time limit") +
                " at t = " + std::to_string(o.end_time) + " s";
  writeWallsCsv(options.output + "/walls.csv", final_state->wallForces());
  const rigs::RigSources& src = in.sources;
  writeRigResult(options.output, o.definition, src.rig_path,
                 src.rig_text + "\n# --material " + src.material_path + "\n" + src.material_text,
                 *final_state, rec, run,
                 [&](const std::string& path) { rigs::writeHopperObservablesH5(path, o); });
  writeFileAtomically(options.output + "/summary.json",
                      summaryJson(run, in, scene, o).dump(2) + "\n");
  std::cerr << "rig: " << run.message << "\n";
  std::cout << in.rig.name << " / " << in.material.particle.name << ":\n"
            << rigs::hopperReportText(o);
}

}  // namespace graintwin::app
