// One run loop for every run (after HOOMD-blue's Simulation.run with attached operations and
// LAMMPS's run + write_restart; architecture.md "One run loop"): a list of named phases (fill,
// slump, discharge...; a plain config is one phase) stepped over one Simulation, with the
// operations attached to the driver rather than to each rig: progress through a callback (the
// phase's name and its own fraction), checkpoints every so many wall-clock seconds and on a
// stop request, and stop requests (SIGINT/SIGTERM) polled before every step.
//
// A rig is a scene builder, its phase list and the state its phases keep (PhaseState): the
// driver puts the current phase, its start time and that state into the checkpoint
// (Simulation::saveCheckpoint's run state), so a run resumed inside any phase takes the same
// steps as an uninterrupted one. Checkpoints are written only between the steps of a phase that
// has begun and not ended (never where one phase ends and the next begins).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "graintwin/sim/run_state_bytes.h"

namespace graintwin::sim {

class Simulation;

struct RunPhase {
  std::string name;  // "fill", "slump", "discharge"...: shown in progress, kept in checkpoints
  // Once when the phase starts (not again when a run resumes inside it): motions, start times.
  std::function<void(Simulation&)> begin;
  // s, the simulated time the phase runs to at most (asked before every step).
  std::function<double(const Simulation&)> end_time;
  // After every step: true ends the phase before its end time (rest, flow stopped). Optional.
  std::function<bool(Simulation&)> done;
  // Once after the phase's last step (measurements). Optional.
  std::function<void(Simulation&)> finish;
};

// What progress callbacks see.
struct PhaseProgress {
  std::string phase;       // the phase's name
  size_t index = 0;        // its position in the list
  size_t count = 0;        // phases in the list
  double start_time = 0;   // s, when the phase began
  double end_time = 0;     // s, its time limit
  double fraction = 0;     // of the phase's span [start_time, end_time] reached, in [0, 1]
  bool phase_end = false;  // the call after the phase's last step
};

// The state a rig's phases keep, saved with the checkpoint and restored on resuming.
struct PhaseState {
  std::function<void(StateBytesWriter&)> save;
  std::function<void(StateBytesReader&)> load;
};

// How the app controls a run. Every member is optional.
struct RunControl {
  // Every `progress_every` steps and once after each phase's last step.
  std::function<void(const Simulation&, const PhaseProgress&)> progress;
  std::int64_t progress_every = 200;
  // Polled before every step: true stops the run (after a checkpoint, when checkpoints are on).
  std::function<bool()> stop_requested;
  // Writes a checkpoint of the simulation with the run state (RunDriver::runState); `why` is
  // "periodic" or "stop". Null: no checkpoints.
  std::function<void(Simulation&, const std::string& run_state, const char* why)> checkpoint;
  double checkpoint_every_s = 0;  // s of wall-clock time between checkpoints; 0: only on stops
  // Resuming: loads the checkpoint into the simulation and returns its run state. Null: the run
  // starts at its first phase.
  std::function<std::string(Simulation&)> resume;
  std::string checkpoint_path;  // the checkpoint's file, for errors in its run state
};

enum class DriverStop {
  completed,    // every phase ran to its end
  interrupted,  // a stop request (the checkpoint, if any, written)
};

// Wall-clock seconds a phase has taken, across a checkpoint and resume (kept in the rig state).
class PhaseWallClock {
 public:
  void start() {
    prior_ = 0;
    running_ = true;
    t0_ = std::chrono::steady_clock::now();
  }
  void stop() {
    prior_ = seconds();
    running_ = false;
  }
  double seconds() const {
    return prior_ +
           (running_ ? std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count()
                     : 0.0);
  }
  void save(StateBytesWriter& w) const {
    w.pod(seconds());
    w.pod<std::uint8_t>(running_ ? 1 : 0);
  }
  void load(StateBytesReader& r) {
    std::uint8_t running = 0;
    r.pod(prior_);
    r.pod(running);
    running_ = running != 0;
    t0_ = std::chrono::steady_clock::now();
  }

 private:
  double prior_ = 0;  // s, before t0_
  bool running_ = false;
  std::chrono::steady_clock::time_point t0_;
};

// A copy of `control` whose progress goes to `rig_progress` (the rig's own observer) too, every
// `every` steps (the rig's cadence).
RunControl withRigProgress(
    const RunControl& control, std::int64_t every,
    std::function<void(const Simulation&, const PhaseProgress&)> rig_progress);

// The name of the phase a checkpoint's run state (RunDriver::runState) is in, and whether it
// had begun; "" for bytes that are no run state.
std::string runStatePhase(const std::string& run_state);

class RunDriver {
 public:
  explicit RunDriver(std::vector<RunPhase> phases, PhaseState state = {});

  // Runs the phases from the first (or, with control.resume, from the checkpoint's phase and
  // state). Throws what the engine throws (SimulationError, InputError), and InputError for a
  // run state of another phase list.
  DriverStop run(Simulation& s, const RunControl& control);

  // The bytes that go into a checkpoint now: phase list, current phase, its start, rig state.
  std::string runState() const;
  // Takes a checkpoint's run state (`source` names it in errors).
  void restore(const std::string& run_state, const std::string& source);

  size_t phaseIndex() const { return phase_; }
  const std::string& phaseName() const;
  // Whether the run resumed from a checkpoint, and its step then (-1: not resumed).
  std::int64_t resumedFromStep() const { return resumed_step_; }

 private:
  bool stepPhase(Simulation& s, const RunControl& control);  // false: interrupted
  void report(const Simulation& s, const RunControl& control, bool phase_end) const;
  void maybeCheckpoint(Simulation& s, const RunControl& control, const char* why);
  std::vector<RunPhase> phases_;
  PhaseState state_;
  size_t phase_ = 0;
  bool begun_ = false;      // the current phase's begin() ran
  double phase_start_ = 0;  // s
  std::int64_t resumed_step_ = -1;
  std::int64_t last_checkpoint_step_ = -1;
  std::chrono::steady_clock::time_point last_checkpoint_;
};

}  // namespace graintwin::sim
