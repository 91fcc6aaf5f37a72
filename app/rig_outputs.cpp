#include "rig_outputs.h"

#include <filesystem>
#include <iostream>

namespace graintwin::app {

using namespace sim;

SnapshotRecorder::SnapshotRecorder(const std::string& out, bool vtk, double interval)
    : interval_(interval) {
  if (vtk) vtk_ = std::make_unique<VtkSeriesWriter>(out + "/vtk");
}

void SnapshotRecorder::offer(const Simulation& s, bool force) {
  const bool due = interval_ > 0 && s.time() + 0.5 * s.dt() >= next_;
  if (!(due || force) || s.stepCount() == last_step_) return;
  stored_.push_back({s.snapshot(), s.stepCount()});
  if (vtk_)
    vtk_->write(stored_.back().state, s.stepCount(), s.walls(), s.meshes(), s.def().domain_min,
                s.def().domain_max);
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
    w.writeWalls(s.wallForces(), definition);
    w.writeRun(summary);
    w.close();
  }
  add_observables(scratch);
  std::filesystem::rename(scratch, out + "/result.h5");
}

void printInputWarnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
}

void addInputWarnings(nlohmann::json& summary, const std::vector<std::string>& warnings) {
  nlohmann::json merged = warnings;  // first, then the run's own
  if (const auto own = summary.find("warnings"); own != summary.end() && own->is_array())
    for (const auto& w : *own) merged.push_back(w);
  summary["warnings"] = std::move(merged);
}

}  // namespace graintwin::app
