// The app's side of the run driver (sim/run_driver.h), the same for plain configs and rig runs:
// stop requests from SIGINT/SIGTERM (StopSignal), checkpoints every --checkpoint-every-s and on
// a stop (noted on the progress line), progress drawn with the phase's name, and the end of an
// interrupted run (RunInterrupted: exit code 1, saying how to resume).
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include "graintwin/sim/run_driver.h"
#include "progress_line.h"
#include "stop_signal.h"

namespace graintwin::app {

// A run stopped by SIGINT/SIGTERM: exit code 1 with where it stopped.
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Checks --resume and the checkpoint path before any setup: a checkpoint that is not a file,
// or --resume without a checkpoint, is an InputError (exit 2).
void checkCheckpointPath(const std::string& checkpoint, bool resume);

// A RunControl that stops on `stop`, draws `progress` (with the phase's name when the run has
// several phases) and, when `checkpoint_every_s` > 0, writes checkpoints through `write` that
// periodically and on a stop, each noted as "sim: checkpoint (why) at t = ..., step ... ->
// `checkpoint_path`".
sim::RunControl appRunControl(
    const StopSignal& stop, ProgressLine& progress, double checkpoint_every_s,
    const std::string& checkpoint_path,
    std::function<void(sim::Simulation&, const std::string& run_state)> write);

// The message of an interrupted run: `what` happened, the outputs in `output` up to there, and
// how to resume when `checkpoint_path` exists.
std::string interruptedMessage(const std::string& what, const std::string& output,
                               const std::string& checkpoint_path, std::int64_t step);

}  // namespace graintwin::app
