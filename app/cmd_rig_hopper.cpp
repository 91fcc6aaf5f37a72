// The hopper form of `graintwin sim RIG --material MATERIAL` (rig_command.h): pour, open the
// gate, discharge, measure; writes OUTDIR/result.h5 (snapshots, walls, /observables with
// force_time), OUTDIR/vtk/, OUTDIR/walls.csv and OUTDIR/summary.json with the observables.md
// keys ("Hopper discharge") at its top level.
#include <iostream>
#include <memory>

#include "graintwin/core/atomic_file.h"
#include "graintwin/sim/output/csv_writer.h"
#include "graintwin/sim/rigs/hopper_report.h"
#include "graintwin/sim/rigs/hopper_run.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/simulation.h"
#include "output_directory.h"
#include "rig_command.h"
#include "rig_outputs.h"
#include "rig_session.h"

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
  const rigs::RigSources& src = in.sources;
  RigSession session(options, rigFingerprint(src.rig_text, src.material_text, src.overrides),
                     in.rig.snapshot_interval, adviseTimeStep(scene.def).warnings);
  std::unique_ptr<Simulation> final_state;
  const rigs::HopperOutcome o = rigs::runHopper(scene, in.rig, {}, &final_state, session.control());
  if (o.interrupted) session.interrupted(*final_state, o.phase, in.rig.name);
  SnapshotRecorder& rec = session.recorder();
  rec.offer(*final_state, true);
  RunSummary run =
      summarize(*final_state, o.fill_wall_time + o.discharge_wall_time,
                o.discharge_ended ? RunStop::rest : RunStop::end_time, rec.stored().size());
  run.config_file = options.rig;
  run.resumed_from_step = session.resumedFromStep();
  run.message = "gate opened at t = " + std::to_string(o.gate_time) + " s" +
                (o.fill_at_rest ? " (fill at rest)" : " (fill time limit)") + ", " +
                (o.discharge_ended ? "discharge ended" : "time limit") +
                " at t = " + std::to_string(o.end_time) + " s";
  writeWallsCsv(options.output + "/walls.csv", final_state->wallForces());
  writeRigResult(options.output, o.definition, src.rig_path,
                 src.rig_text + "\n# --material " + src.material_path + "\n" + src.material_text,
                 *final_state, rec, run,
                 [&](const std::string& path) { rigs::writeHopperObservablesH5(path, o); });
  writeFileAtomically(options.output + "/summary.json",
                      summaryJson(run, in, scene, o).dump(2) + "\n");
  session.completed();
  std::cerr << "rig: " << run.message << "\n";
  std::cout << in.rig.name << " / " << in.material.particle.name << ":\n"
            << rigs::hopperReportText(o);
}

}  // namespace graintwin::app
