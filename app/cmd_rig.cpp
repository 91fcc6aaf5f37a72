// The rig form of `graintwin sim` (rig_command.h): fill, release, rest, measure; writes
// OUTDIR/result.h5 (snapshots, walls, /observables), OUTDIR/vtk/, OUTDIR/walls.csv and
// OUTDIR/summary.json with the observables.md keys at its top level.
#include <unistd.h>

#include <filesystem>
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
#include "progress_line.h"
#include "rig_command.h"

namespace graintwin::app {

namespace {

using namespace sim;

// The output writers are gaining mesh walls (walls then meshes, as Simulation::wallForces());
// these two calls work with the writers before and after that change.
template <class Writer>
void writeVtk(Writer& vtk, const Snapshot& snap, const Simulation& s) {
  if constexpr (requires {
                  vtk.write(snap, 0, s.walls(), s.meshes(), s.def().domain_min, s.def().domain_max);
                })
    vtk.write(snap, s.stepCount(), s.walls(), s.meshes(), s.def().domain_min, s.def().domain_max);
  else
    vtk.write(snap, s.stepCount(), s.walls(), s.def().domain_min, s.def().domain_max);
}

template <class Writer>
void writeWallGroups(Writer& w, const std::vector<WallForceHistory>& forces,
                     const SimulationDef& def) {
  if constexpr (requires { w.writeWalls(forces, def); }) {
    w.writeWalls(forces, def);
  } else {
    // Analytic walls only (the tube meshes' forces are in walls.csv).
    const std::vector<WallForceHistory> walls(forces.begin(), forces.begin() + def.walls.size());
    w.writeWalls(walls, def.walls);
  }
}

struct StoredSnapshot {
  Snapshot state;
  std::int64_t step = 0;
};

// Keeps snapshots every interval (and the phase ends), writes VTK as they come.
class SnapshotRecorder {
 public:
  SnapshotRecorder(const std::string& out, bool vtk, double interval) : interval_(interval) {
    if (vtk) vtk_ = std::make_unique<VtkSeriesWriter>(out + "/vtk");
  }
  void offer(const Simulation& s, bool force) {
    const bool due = interval_ > 0 && s.time() + 0.5 * s.dt() >= next_;
    if (!(due || force) || s.stepCount() == last_step_) return;
    stored_.push_back({s.snapshot(), s.stepCount()});
    if (vtk_) writeVtk(*vtk_, stored_.back().state, s);
    last_step_ = s.stepCount();
    while (interval_ > 0 && next_ <= s.time() + 0.5 * s.dt()) next_ += interval_;
  }
  const std::vector<StoredSnapshot>& stored() const { return stored_; }

 private:
  double interval_;
  double next_ = 0;
  std::int64_t last_step_ = -1;
  std::vector<StoredSnapshot> stored_;
  std::unique_ptr<VtkSeriesWriter> vtk_;
};

void writeResult(const std::string& out, const rigs::SlumpInputs& in, const Simulation& s,
                 const SnapshotRecorder& rec, const RunSummary& summary,
                 const rigs::SlumpOutcome& o) {
  // Written under a scratch name, completed with the observables, then renamed in.
  const std::string scratch = out + "/.result-rig.h5";
  {
    ResultWriter w(scratch, o.definition,
                   {in.rig_path,
                    in.rig_text + "\n# --material " + in.material_path + "\n" + in.material_text});
    for (const auto& snap : rec.stored()) w.writeSnapshot(snap.state, snap.step);
    writeWallGroups(w, s.wallForces(), o.definition);
    w.writeRun(summary);
    w.close();
  }
  rigs::writeSlumpObservablesH5(scratch, o);
  std::filesystem::rename(scratch, out + "/result.h5");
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
  return j;
}

}  // namespace

void runRig(const RigRunOptions& options) {
  rigs::SlumpInputs in = rigs::loadSlumpInputs(options.rig, options.material, options.overrides);
  if (options.threads >= 0) in.rig.threads = options.threads;
  const rigs::SlumpScene scene = rigs::buildSlumpScene(in.rig, in.material);
  std::filesystem::create_directories(options.output);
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
