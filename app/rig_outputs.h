// What every rig run writes besides its observables: VTK snapshots as they come and the kept
// snapshots for result.h5 (SnapshotRecorder), and result.h5 itself (snapshots, wall forces,
// the run summary, then the rig's /observables), written under a scratch name and renamed in.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "graintwin/sim/output/result_writer.h"
#include "graintwin/sim/output/vtk_writer.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::app {

struct StoredSnapshot {
  sim::Snapshot state;
  std::int64_t step = 0;
};

// Keeps snapshots every interval [s] (and when forced), writes VTK as they come.
class SnapshotRecorder {
 public:
  SnapshotRecorder(const std::string& out, bool vtk, double interval);
  void offer(const sim::Simulation& s, bool force);
  const std::vector<StoredSnapshot>& stored() const { return stored_; }

 private:
  double interval_;
  double next_ = 0;
  std::int64_t last_step_ = -1;
  std::vector<StoredSnapshot> stored_;
  std::unique_ptr<sim::VtkSeriesWriter> vtk_;
};

// OUT/result.h5 of a rig run: `definition` (with the rig's wall or mesh motions), the rig and
// material texts as the source, the snapshots, the wall forces and the summary; then
// `add_observables(path)` completes the closed scratch file before it is renamed in.
void writeRigResult(const std::string& out, const sim::SimulationDef& definition,
                    const std::string& rig_path, const std::string& source_text,
                    const sim::Simulation& s, const SnapshotRecorder& rec,
                    const sim::RunSummary& summary,
                    const std::function<void(const std::string&)>& add_observables);

// The inputs' plausibility warnings (rig_plausibility.h): printed on stderr before the run
// ("warning: ..."), and added to summary.json's "warnings" (created when missing).
void printInputWarnings(const std::vector<std::string>& warnings);
void addInputWarnings(nlohmann::json& summary, const std::vector<std::string>& warnings);

}  // namespace graintwin::app
