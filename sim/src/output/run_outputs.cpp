#include "graintwin/sim/output/run_outputs.h"

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <type_traits>

#include "graintwin/core/error.h"
#include "graintwin/core/state_hash.h"
#include "graintwin/sim/output/csv_writer.h"
#include "graintwin/sim/output/snapshot_journal.h"

namespace graintwin::sim {

void checkOutputDirectory(const std::string& directory, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::path p(directory); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec))
        GT_INPUT_ERROR((InputLocation{"", 0, 0, option}),
                       "'" + p.string() + "' exists and is not a directory (the output " +
                           (p == fs::path(directory) ? "folder" : "folder's parent") + ")");
      return;
    }
    if (p == p.parent_path()) return;
  }
}

RunOutputs::RunOutputs(std::string directory, const Simulation& sim, const ResultMetadata& metadata,
                       OutputOptions options)
    : directory_(std::move(directory)) {
  checkOutputDirectory(directory_, "output directory");
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) throw Error("cannot create " + directory_ + ": " + ec.message(), GT_CODE_LOCATION);
  result_ = std::make_unique<ResultWriter>(path("result.h5"), sim.def(), metadata);
  if (options.vtk) vtk_ = std::make_unique<VtkSeriesWriter>(path("vtk"));
}

RunOutputs::~RunOutputs() = default;

bool RunOutputs::snapshotDue(const Simulation& sim) const {
  const double interval = sim.def().snapshot_interval;
  return interval > 0 && sim.time() + 0.5 * sim.dt() >= next_snapshot_;
}

void RunOutputs::snapshot(const Simulation& sim) {
  GT_ASSERT(result_);
  if (sim.stepCount() == last_step_) return;
  const Snapshot s = sim.snapshot();
  result_->writeSnapshot(s, sim.stepCount());
  if (vtk_)
    vtk_->write(s, sim.stepCount(), sim.walls(), sim.meshes(), sim.def().domain_min,
                sim.def().domain_max);
  if (!fingerprint_.empty()) {
    if (!journal_) journal_ = std::make_unique<SnapshotJournal>(path(kJournalFile), fingerprint_);
    journal_->snapshot(s, sim.stepCount());
  }
  counted(sim, sim.stepCount(), sim.time());
}

void RunOutputs::counted(const Simulation& sim, std::int64_t step, double time) {
  ++snapshots_;
  last_step_ = step;
  const double interval = sim.def().snapshot_interval;
  if (interval > 0)
    while (next_snapshot_ <= time + 0.5 * sim.dt()) next_snapshot_ += interval;
}

void RunOutputs::enableCheckpoints(std::string fingerprint) {
  GT_ASSERT(!fingerprint.empty() && snapshots_ == 0 && !journal_);
  fingerprint_ = std::move(fingerprint);
}

void RunOutputs::checkpoint(Simulation& sim, const std::string& run_state) {
  GT_ASSERT(!fingerprint_.empty());
  if (!journal_) journal_ = std::make_unique<SnapshotJournal>(path(kJournalFile), fingerprint_);
  journal_->mark(sim.stepCount(), snapshots_);  // first: the checkpoint must find its mark
  sim.saveCheckpoint(path(kCheckpointFile), fingerprint_, run_state);
}

std::int64_t RunOutputs::resume(Simulation& sim, std::string* run_state) {
  GT_ASSERT(!fingerprint_.empty() && result_ && snapshots_ == 0 && !journal_);
  const std::string checkpoint_path = path(kCheckpointFile), journal_path = path(kJournalFile);
  const JournalReplay replay = replayJournal(
      journal_path, fingerprint_, checkpoint_path,
      [&] {
        sim.loadCheckpoint(checkpoint_path, fingerprint_, run_state);
        return sim.stepCount();
      },
      [&](const Snapshot& s, std::int64_t at) {
        result_->writeSnapshot(s, at);
        if (vtk_) vtk_->adopt(s.time, at);
        counted(sim, at, s.time);
      });
  if (vtk_) vtk_->writeCollections();
  journal_ = std::make_unique<SnapshotJournal>(journal_path, fingerprint_, replay.end);
  // What the interrupted run wrote after its checkpoint goes (the resumed run writes it again).
  removeAfterCheckpoint(directory_, vtk_ ? vtk_->directory() : "", replay.step, replay.last_kept);
  resumed_from_step_ = replay.step;
  return replay.step;
}

void RunOutputs::removeCheckpoint() {
  journal_.reset();
  std::error_code ec;
  std::filesystem::remove(path(kCheckpointFile), ec);
  std::filesystem::remove(path(kJournalFile), ec);
}

void RunOutputs::finish(const Simulation& sim, RunSummary summary) {
  GT_ASSERT(result_);
  summary.snapshots = snapshots_;
  summary.resumed_from_step = resumed_from_step_;
  writeWallsCsv(path("walls.csv"), sim.wallForces());
  result_->writeWalls(sim.wallForces(), sim.def());
  result_->writeRun(summary);
  result_->close();
  result_.reset();
  writeSummary(path("summary.json"), summary);
}

void RunOutputs::abandon(RunSummary summary) {
  summary.snapshots = snapshots_;
  summary.resumed_from_step = resumed_from_step_;
  result_.reset();
  writeSummary(path("summary.json"), summary);
}

}  // namespace graintwin::sim
