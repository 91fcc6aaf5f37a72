#include "rig_outputs.h"

#include <filesystem>
#include <iostream>

#include "graintwin/sim/output/run_outputs.h"

namespace graintwin::app {

using namespace sim;

SnapshotRecorder::SnapshotRecorder(const std::string& out, bool vtk, double interval)
    : out_(out), interval_(interval) {
  if (vtk) vtk_ = std::make_unique<VtkSeriesWriter>(out + "/vtk");
}

SnapshotRecorder::~SnapshotRecorder() = default;

void SnapshotRecorder::offer(const Simulation& s, bool force) {
  const bool due = interval_ > 0 && s.time() + 0.5 * s.dt() >= next_;
  if (!(due || force) || s.stepCount() == last_step_) return;
  Snapshot snapshot = s.snapshot();
  if (vtk_)
    vtk_->write(snapshot, s.stepCount(), s.walls(), s.meshes(), s.def().domain_min,
                s.def().domain_max);
  if (!fingerprint_.empty()) {
    if (!journal_)
      journal_ = std::make_unique<SnapshotJournal>(out_ + "/" + kJournalFile, fingerprint_);
    journal_->snapshot(snapshot, s.stepCount());
  }
  keep(std::move(snapshot), s.stepCount(), s.dt());
}

void SnapshotRecorder::keep(Snapshot snapshot, std::int64_t step, double dt) {
  const double time = snapshot.time;
  stored_.push_back({std::move(snapshot), step});
  last_step_ = step;
  while (interval_ > 0 && next_ <= time + 0.5 * dt) next_ += interval_;
}

void SnapshotRecorder::enableCheckpoints(std::string fingerprint) {
  fingerprint_ = std::move(fingerprint);
}

void SnapshotRecorder::checkpoint(Simulation& s, const std::string& run_state) {
  if (!journal_)
    journal_ = std::make_unique<SnapshotJournal>(out_ + "/" + kJournalFile, fingerprint_);
  journal_->mark(s.stepCount(), stored_.size());  // first: the checkpoint must find its mark
  s.saveCheckpoint(out_ + "/" + kCheckpointFile, fingerprint_, run_state);
}

std::string SnapshotRecorder::resume(Simulation& s) {
  const std::string checkpoint = out_ + "/" + kCheckpointFile, journal = out_ + "/" + kJournalFile;
  std::string run_state;
  const JournalReplay replay = replayJournal(
      journal, fingerprint_, checkpoint,
      [&] {
        s.loadCheckpoint(checkpoint, fingerprint_, &run_state);
        return s.stepCount();
      },
      [&](const Snapshot& snapshot, std::int64_t step) {
        if (vtk_) vtk_->adopt(snapshot.time, step);
        keep(snapshot, step, s.dt());
      });
  if (vtk_) vtk_->writeCollections();
  journal_ = std::make_unique<SnapshotJournal>(journal, fingerprint_, replay.end);
  removeAfterCheckpoint(out_, vtk_ ? vtk_->directory() : "", replay.step, replay.last_kept);
  return run_state;
}

void SnapshotRecorder::removeCheckpoint() {
  journal_.reset();
  std::error_code ec;
  std::filesystem::remove(out_ + "/" + kCheckpointFile, ec);
  std::filesystem::remove(out_ + "/" + kJournalFile, ec);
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
