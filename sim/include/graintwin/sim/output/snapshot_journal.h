// OUTDIR/snapshots.journal: every snapshot a checkpointed run wrote, with a mark at each
// checkpoint, so that a resumed run puts the snapshots from before its checkpoint into its
// result.h5 (plain configs: RunOutputs; rig runs: their snapshot recorder).
//
// Layout: magic "GTSNAPJ1", the fingerprint (uint64 length, bytes), then records: kind (uint32:
// 1 snapshot, 2 checkpoint mark), payload length (uint64), payload, FNV-1a 64 of the payload. A
// snapshot's payload: step, time, count N, then id, position, velocity, angular velocity
// (N x 3), radius, material; a mark's: step and the number of snapshots before it. Each record
// is flushed as written, so a killed run leaves every record up to the last one complete; a
// damaged tail is ignored (and cut off) on resuming.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

class SnapshotJournal {
 public:
  // Starts a fresh journal, or (offset > 0) appends to the one there after cutting it at `offset`.
  SnapshotJournal(std::string path, const std::string& fingerprint, std::uintmax_t offset = 0);
  ~SnapshotJournal();
  SnapshotJournal(const SnapshotJournal&) = delete;
  SnapshotJournal& operator=(const SnapshotJournal&) = delete;

  void snapshot(const Snapshot& s, std::int64_t step);
  // A checkpoint at `step` with `snapshots` snapshots written before it.
  void mark(std::int64_t step, std::uint64_t snapshots);

 private:
  void record(std::uint32_t kind, const std::string& payload);
  void write(const std::string& bytes);
  std::string path_;
  std::FILE* file_ = nullptr;
};

struct JournalReplay {
  std::uintmax_t end = 0;       // offset after the checkpoint's mark (to append from)
  std::int64_t step = 0;        // the checkpoint's step
  std::int64_t last_kept = -1;  // step of the last snapshot before the mark
};

// Resuming: checks that the journal at `journal_path` was written with `fingerprint` (else an
// InputError naming `checkpoint_path`: another configuration), calls `load_checkpoint` (which
// loads the checkpoint and returns its step), then `take(snapshot, step)` for every snapshot
// before that step's mark, in order. InputError when the journal is missing, damaged, or has
// no mark for the step.
JournalReplay replayJournal(const std::string& journal_path, const std::string& fingerprint,
                            const std::string& checkpoint_path,
                            const std::function<std::int64_t()>& load_checkpoint,
                            const std::function<void(const Snapshot&, std::int64_t)>& take);

// What an interrupted run wrote after its checkpoint at `step`: VTK files in `vtk_directory`
// ("" for none) of later steps (and of that step unless it is `last_kept`, a snapshot due
// there), and result.h5 temporary files in `directory` of other processes. Removes them.
void removeAfterCheckpoint(const std::string& directory, const std::string& vtk_directory,
                           std::int64_t step, std::int64_t last_kept);

}  // namespace graintwin::sim
