#include "run_control.h"

#include <filesystem>
#include <sstream>

#include "graintwin/core/error.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::app {

void checkCheckpointPath(const std::string& checkpoint, bool resume) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(checkpoint, ec);
  if (exists && !std::filesystem::is_regular_file(checkpoint, ec))
    GT_INPUT_ERROR((InputLocation{checkpoint, 0, 0, resume ? "--resume" : "-o"}),
                   "exists but is not a checkpoint file (a directory?); move it away");
  if (resume && !exists)
    GT_INPUT_ERROR((InputLocation{checkpoint, 0, 0, "--resume"}),
                   "no checkpoint to resume from (a run writes one every --checkpoint-every-s "
                   "and on SIGINT/SIGTERM, and removes it once complete); run without --resume "
                   "to start afresh");
}

sim::RunControl appRunControl(
    const StopSignal& stop, ProgressLine& progress, double checkpoint_every_s,
    const std::string& checkpoint_path,
    std::function<void(sim::Simulation&, const std::string& run_state)> write) {
  sim::RunControl c;
  c.stop_requested = [&stop] { return stop.requested(); };
  c.checkpoint_path = checkpoint_path;
  if (checkpoint_every_s <= 0) return c;
  c.checkpoint_every_s = checkpoint_every_s;
  c.checkpoint = [&stop, &progress, checkpoint_path, write = std::move(write)](
                     sim::Simulation& s, const std::string& run_state, const char* why) {
    write(s, run_state);
    std::ostringstream m;
    m << "sim: checkpoint (" << (std::string(why) == "stop" ? stop.name() : why)
      << ") at t = " << s.time() << " s, step " << s.stepCount() << " -> " << checkpoint_path;
    progress.note(m.str());
  };
  return c;
}

std::string interruptedMessage(const std::string& what, const std::string& output,
                               const std::string& checkpoint_path, std::int64_t step) {
  std::error_code ec;
  const bool resumable = std::filesystem::exists(checkpoint_path, ec);
  return what + "; the outputs in " + output + " are complete up to there" +
         (resumable ? "; continue with --resume (from its checkpoint at step " +
                          std::to_string(step) + ")"
                    : "; no checkpoint (--checkpoint-every-s 0): it cannot be resumed");
}

}  // namespace graintwin::app
