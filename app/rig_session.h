// What every rig run of `graintwin sim RIG --material M` shares around the run driver
// (sim/run_driver.h), as plain configs have it: --resume and the checkpoint checked before the
// setup, an earlier run's checkpoint removed when starting afresh, SIGINT/SIGTERM stopping the
// run after a checkpoint, checkpoints every --checkpoint-every-s, snapshots offered at every
// progress report, one progress line naming the phase ("sim: fill 40.0 % ..."), the time-step
// warnings on the terminal, and the end of an interrupted run (summary.json saying so, exit 1
// saying how to resume).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "graintwin/sim/run_driver.h"
#include "graintwin/sim/simulation.h"
#include "progress_line.h"
#include "rig_command.h"
#include "rig_outputs.h"
#include "stop_signal.h"

namespace graintwin::app {

// Before any setup: a checkpoint in OUTDIR that is not a file, or --resume without one, is an
// InputError (exit 2).
void checkRigCheckpoint(const RigRunOptions& options);

// What identifies a rig run's configuration in its checkpoint: the rig and material texts and
// the routed overrides.
std::string rigFingerprint(const std::string& rig_text, const std::string& material_text,
                           const std::vector<std::string>& overrides);

class RigSession {
 public:
  // Call once the scene is built (OUTDIR exists): `snapshot_interval` [s] as the rig says,
  // `time_step_warnings` the scene's (adviseTimeStep), printed now.
  RigSession(const RigRunOptions& options, const std::string& fingerprint, double snapshot_interval,
             const std::vector<std::string>& time_step_warnings);
  RigSession(const RigSession&) = delete;
  RigSession& operator=(const RigSession&) = delete;

  SnapshotRecorder& recorder() { return recorder_; }
  const sim::RunControl& control() const { return control_; }
  // s of wall-clock time since the session began.
  double elapsedSeconds() const { return progress_.elapsedSeconds(); }
  // The checkpoint's step of a resumed run, -1 otherwise.
  std::int64_t resumedFromStep() const { return resumed_from_step_; }

  // After a stopped run: writes OUTDIR/summary.json (completed: false, the phase it stopped
  // in) and throws RunInterrupted saying how to resume.
  [[noreturn]] void interrupted(const sim::Simulation& s, const std::string& phase,
                                const std::string& rig_name);
  // After a completed run, its outputs written: removes the checkpoint and journal.
  void completed();

 private:
  const RigRunOptions& options_;
  std::string checkpoint_;
  StopSignal stop_;
  ProgressLine progress_;
  SnapshotRecorder recorder_;
  sim::RunControl control_;
  std::int64_t resumed_from_step_ = -1;
};

}  // namespace graintwin::app
