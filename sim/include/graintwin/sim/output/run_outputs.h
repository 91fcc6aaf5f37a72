// Everything `graintwin sim` writes into its output directory, kept consistent:
//   result.h5      snapshots, wall forces, observables, metadata (renamed in when complete)
//   vtk/           particles_<step>.vtp, walls_<step>.vtp, particles.pvd, walls.pvd
//   walls.csv      wall force and torque against time
//   summary.json   run facts; written last, so its presence means the rest is complete
//   checkpoint.bin, snapshots.journal   while a checkpointed run is unfinished
//                  (docs/checkpoints.md)
// Each file appears complete or not at all (temporary name, then rename).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "graintwin/sim/output/result_writer.h"
#include "graintwin/sim/output/run_summary.h"
#include "graintwin/sim/output/snapshot_journal.h"
#include "graintwin/sim/output/vtk_writer.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

struct OutputOptions {
  bool vtk = true;  // write OUTDIR/vtk/
};

inline constexpr const char* kCheckpointFile = "checkpoint.bin";
inline constexpr const char* kJournalFile = "snapshots.journal";

// Refuses (InputError naming `option` and the path) an output directory that exists as
// something else than a directory, or below a path that does. Cheap: for before a long setup.
void checkOutputDirectory(const std::string& directory, const std::string& option);

class RunOutputs {
 public:
  // Creates the directory (and vtk/) and opens result.h5's temporary file.
  RunOutputs(std::string directory, const Simulation& sim, const ResultMetadata& metadata,
             OutputOptions options = {});
  ~RunOutputs();

  // True when the snapshot interval says the current state is due (def.snapshot_interval).
  bool snapshotDue(const Simulation& sim) const;
  // Writes the current state (HDF5 and VTK) unless this step already has a snapshot.
  void snapshot(const Simulation& sim);
  // Writes walls.csv, completes and renames result.h5, then writes summary.json.
  void finish(const Simulation& sim, RunSummary summary);
  // After a failure: drops result.h5's temporary file and writes summary.json saying why.
  void abandon(RunSummary summary);

  // Makes the run checkpointable and resumable (docs/checkpoints.md); call before the first
  // snapshot. Every snapshot then also goes into OUTDIR/snapshots.journal, so that a run
  // resumed from a checkpoint puts the snapshots written before it into its result.h5.
  // `fingerprint` (non-empty) identifies the configuration: a checkpoint or journal written
  // with another one is refused.
  void enableCheckpoints(std::string fingerprint);
  // Checkpoints (need enableCheckpoints): marks the snapshots written so far in the
  // journal, then writes OUTDIR/checkpoint.bin (Simulation::saveCheckpoint, atomic) with the
  // run driver's state (run_driver.h).
  void checkpoint(Simulation& sim, const std::string& run_state = {});
  // Resuming (needs enableCheckpoints; call before any snapshot): loads
  // OUTDIR/checkpoint.bin into `sim` and takes the snapshots up to its step from the journal
  // into result.h5 and the VTK collections; VTK files that the interrupted run wrote after
  // the checkpoint are removed, as are result.h5 temporary files that a killed run left.
  // Throws InputError when the checkpoint or journal belongs to another configuration, is
  // missing or damaged. Returns the step; `run_state` receives the checkpoint's run state.
  std::int64_t resume(Simulation& sim, std::string* run_state = nullptr);
  // After a completed run: removes checkpoint.bin and the journal (nothing left to resume).
  void removeCheckpoint();
  // The checkpoint's step when resumed, else -1.
  std::int64_t resumedFromStep() const { return resumed_from_step_; }

  size_t snapshots() const { return snapshots_; }
  const std::string& directory() const { return directory_; }
  std::string path(const std::string& name) const { return directory_ + "/" + name; }

 private:
  void counted(const Simulation& sim, std::int64_t step, double time);  // a snapshot was written
  std::string directory_;
  std::unique_ptr<ResultWriter> result_;
  std::unique_ptr<VtkSeriesWriter> vtk_;
  std::unique_ptr<SnapshotJournal> journal_;
  std::string fingerprint_;  // "" without checkpoints
  std::int64_t resumed_from_step_ = -1;
  size_t snapshots_ = 0;
  std::int64_t last_step_ = -1;
  double next_snapshot_ = 0;  // s
};

}  // namespace graintwin::sim
