// The rig form of `graintwin sim` (rig_command.h), dispatched by the rig file's [rig] type
// (the hopper: cmd_rig_hopper.cpp). The slump: fill, release, rest, measure; writes
// OUTDIR/result.h5 (snapshots, walls, /observables), OUTDIR/vtk/, OUTDIR/walls.csv and
// OUTDIR/summary.json with the observables.md keys at its top level.
#include <unistd.h>

#include <iostream>
#include <memory>

#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"
#include "graintwin/sim/output/csv_writer.h"
#include "graintwin/sim/output/result_writer.h"
#include "graintwin/sim/output/vtk_writer.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/rigs/slump_report.h"
#include "graintwin/sim/rigs/slump_run.h"
#include "graintwin/sim/simulation.h"
#include "output_directory.h"
#include "progress_line.h"
#include "rig_command.h"
#include "rig_outputs.h"

namespace graintwin::app {

namespace {

using namespace sim;

void writeResult(const std::string& out, const rigs::SlumpInputs& in, const Simulation& s,
                 const SnapshotRecorder& rec, const RunSummary& summary,
                 const rigs::SlumpOutcome& o) {
  writeRigResult(out, o.definition, in.rig_path,
                 in.rig_text + "\n# --material " + in.material_path + "\n" + in.material_text, s,
                 rec, summary,
                 [&](const std::string& path) { rigs::writeSlumpObservablesH5(path, o); });
}

nlohmann::json summaryJson(const RunSummary& run, const rigs::SlumpInputs& in,
                           const rigs::SlumpScene& scene, const rigs::SlumpOutcome& o) {
  nlohmann::json j = toJson(run);
  j["kind"] = "rig_simulation";
  j["rig_file"] = in.rig_path;
  j["material_file"] = in.material_path;
  j["rig"] = in.rig.name;
  j["material"] = in.material.particle.name;
  j["overrides"] = in.overrides;
  j["fill_wall_time_s"] = o.fill_wall_time;
  j["slump_wall_time_s"] = o.slump_wall_time;
  const nlohmann::json observables = rigs::slumpObservablesJson(o, scene);
  for (const auto& [key, value] : observables.items()) j[key] = value;
  addInputWarnings(j, in.warnings);
  return j;
}

}  // namespace

void runRig(const RigRunOptions& options) {
  const OutputFolderLock lock = lockOutputFolder(options.output);  // one run per folder
  const std::string type = rigs::rigType(options.rig);
  if (type == "hopper") return runHopperRig(options);
  if (type == "drop" || type == "incline" || type == "drum") return runSmallRig(options, type);
  rigs::SlumpInputs in = rigs::loadSlumpInputs(options.rig, options.material, options.overrides);
  printInputWarnings(in.warnings);
  if (options.threads >= 0) in.rig.threads = options.threads;
  const rigs::SlumpScene scene = rigs::buildSlumpScene(in.rig, in.material);
  createOutputDirectory(options.output);
  std::cerr << "rig: " << in.rig.name << " with " << in.material.particle.name << ": pouring "
            << scene.fill_count << (in.material.shapes.empty() ? " spheres" : " clumps")
            << ", dt = " << scene.def.dt << " s, C_e used " << scene.cohesion_pp << " J/m^3\n";
  SnapshotRecorder rec(options.output, options.vtk, in.rig.snapshot_interval);
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  ProgressLine fill_line(std::cerr, terminal, in.rig.fill_time_limit);
  std::unique_ptr<ProgressLine> slump_line;
  std::int64_t slump_first_step = 0;  // the slump line counts its own steps
  rigs::SlumpObserver observer;
  observer.progress = [&](const Simulation& s, rigs::SlumpPhase phase) {
    rec.offer(s, false);
    if (phase == rigs::SlumpPhase::fill) return fill_line.update(s.time(), s.stepCount());
    if (!slump_line) {
      fill_line.finish(s.time(), s.stepCount());
      slump_line =
          std::make_unique<ProgressLine>(std::cerr, terminal, s.time() + in.rig.slump_time_limit);
      slump_first_step = s.stepCount();
    }
    slump_line->update(s.time(), s.stepCount() - slump_first_step);
  };
  std::unique_ptr<Simulation> final_state;
  const rigs::SlumpOutcome o = rigs::runSlump(scene, in.rig, observer, &final_state);
  if (slump_line)
    slump_line->finish(final_state->time(), final_state->stepCount() - slump_first_step);
  rec.offer(*final_state, true);
  RunSummary run =
      summarize(*final_state, o.fill_wall_time + o.slump_wall_time,
                o.slump_at_rest ? RunStop::rest : RunStop::end_time, rec.stored().size());
  run.config_file = options.rig;
  run.message = "released at t = " + std::to_string(o.release_time) + " s" +
                (o.fill_at_rest ? " (fill at rest)" : " (fill time limit)") + ", " +
                (o.slump_at_rest ? "pile at rest" : "time limit") +
                " at t = " + std::to_string(o.end_time) + " s";
  writeWallsCsv(options.output + "/walls.csv", final_state->wallForces());
  writeResult(options.output, in, *final_state, rec, run, o);
  writeFileAtomically(options.output + "/summary.json",
                      summaryJson(run, in, scene, o).dump(2) + "\n");
  std::cerr << "rig: " << run.message << "\n";
  std::cout << in.rig.name << " / " << in.material.particle.name << ":\n"
            << rigs::slumpReportText(o);
}

}  // namespace graintwin::app
