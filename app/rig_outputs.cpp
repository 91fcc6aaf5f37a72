#include "rig_outputs.h"

#include <filesystem>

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

}  // namespace

SnapshotRecorder::SnapshotRecorder(const std::string& out, bool vtk, double interval)
    : interval_(interval) {
  if (vtk) vtk_ = std::make_unique<VtkSeriesWriter>(out + "/vtk");
}

void SnapshotRecorder::offer(const Simulation& s, bool force) {
  const bool due = interval_ > 0 && s.time() + 0.5 * s.dt() >= next_;
  if (!(due || force) || s.stepCount() == last_step_) return;
  stored_.push_back({s.snapshot(), s.stepCount()});
  if (vtk_) writeVtk(*vtk_, stored_.back().state, s);
  last_step_ = s.stepCount();
  while (interval_ > 0 && next_ <= s.time() + 0.5 * s.dt()) next_ += interval_;
}

void writeRigResult(const std::string& out, const SimulationDef& definition,
                    const std::string& rig_path, const std::string& source_text,
                    const Simulation& s, const SnapshotRecorder& rec, const RunSummary& summary,
                    const std::function<void(const std::string&)>& add_observables) {
  // Written under a scratch name, completed with the observables, then renamed in.
  const std::string scratch = out + "/.result-rig.h5";
  {
    ResultWriter w(scratch, definition, {rig_path, source_text});
    for (const auto& snap : rec.stored()) w.writeSnapshot(snap.state, snap.step);
    writeWallGroups(w, s.wallForces(), definition);
    w.writeRun(summary);
    w.close();
  }
  add_observables(scratch);
  std::filesystem::rename(scratch, out + "/result.h5");
}

}  // namespace graintwin::app
