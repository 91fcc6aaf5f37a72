#include "rig_session.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "graintwin/core/atomic_file.h"
#include "graintwin/core/state_hash.h"
#include "graintwin/sim/output/run_outputs.h"
#include "graintwin/sim/output/run_summary.h"
#include "run_control.h"

namespace graintwin::app {

void checkRigCheckpoint(const RigRunOptions& options) {
  sim::checkOutputDirectory(options.output, "--output");  // as createOutputDirectory names it
  checkCheckpointPath(options.output + "/" + sim::kCheckpointFile, options.resume);
}

std::string rigFingerprint(const std::string& rig_text, const std::string& material_text,
                           const std::vector<std::string>& overrides) {
  StateHash h;
  h.addBytes(rig_text.data(), rig_text.size());
  h.addBytes("\n--material\n", 12);
  h.addBytes(material_text.data(), material_text.size());
  for (const auto& o : overrides) {
    h.addBytes("\n--set ", 7);
    h.addBytes(o.data(), o.size());
  }
  return "graintwin rig " + h.hex() + " (" + std::to_string(rig_text.size()) + " + " +
         std::to_string(material_text.size()) + " bytes, " + std::to_string(overrides.size()) +
         " overrides)";
}

namespace {

void removeEarlierCheckpoint(const std::string& output, const std::string& checkpoint) {
  std::error_code ec;
  if (std::filesystem::exists(checkpoint, ec))
    std::cerr << "sim: starting afresh: removing the checkpoint of an earlier run, " << checkpoint
              << " (pass --resume to continue from it)\n";
  std::filesystem::remove(checkpoint, ec);
  std::filesystem::remove(output + "/" + sim::kJournalFile, ec);
}

}  // namespace

RigSession::RigSession(const RigRunOptions& options, const std::string& fingerprint,
                       double snapshot_interval, const std::vector<std::string>& time_step_warnings)
    : options_(options),
      checkpoint_(options.output + "/" + sim::kCheckpointFile),
      progress_(std::cerr, ::isatty(STDERR_FILENO) == 1, 0),
      recorder_(options.output, options.vtk, snapshot_interval) {
  for (const auto& w : time_step_warnings) std::cerr << "warning: " << w << "\n";
  if (!options.resume) removeEarlierCheckpoint(options.output, checkpoint_);
  // A resumed run keeps its journal even without further checkpoints, for the next resume.
  if (options.checkpoint_every > 0 || options.resume) recorder_.enableCheckpoints(fingerprint);
  control_ = appRunControl(
      stop_, progress_, options.checkpoint_every, checkpoint_,
      [this](sim::Simulation& s, const std::string& state) { recorder_.checkpoint(s, state); });
  control_.progress = [this](const sim::Simulation& s, const sim::PhaseProgress& p) {
    recorder_.offer(s, false);
    progress_.setPhase(p.phase, p.start_time, p.end_time, s.time(), s.stepCount());
    progress_.update(s.time(), s.stepCount());
    if (!p.phase_end) return;
    progress_.finish(s.time(), s.stepCount());
    std::ostringstream m;
    m << "sim: " << p.phase << " ended at t = " << s.time() << " s, step " << s.stepCount();
    progress_.note(m.str());
  };
  if (options.resume)
    control_.resume = [this](sim::Simulation& s) {
      std::string state = recorder_.resume(s);
      resumed_from_step_ = s.stepCount();
      std::cerr << "sim: resumed from " << checkpoint_ << " at t = " << s.time() << " s, step "
                << s.stepCount() << ", in the " << sim::runStatePhase(state) << " phase ("
                << recorder_.stored().size() << " earlier snapshots kept)\n";
      return state;
    };
}

void RigSession::interrupted(const sim::Simulation& s, const std::string& phase,
                             const std::string& rig_name) {
  progress_.finish(s.time(), s.stepCount());
  sim::RunSummary run =
      sim::summarize(s, elapsedSeconds(), sim::RunStop::interrupted, recorder_.stored().size());
  run.config_file = options_.rig;
  run.resumed_from_step = resumed_from_step_;
  std::ostringstream m;
  m << "interrupted by " << stop_.name() << " in the " << phase << " phase at t = " << s.time()
    << " s, step " << s.stepCount();
  run.message = m.str();
  nlohmann::json j = sim::toJson(run);
  j["kind"] = "rig_simulation";
  j["rig_file"] = options_.rig;
  j["material_file"] = options_.material;
  j["rig"] = rig_name;
  j["phase"] = phase;
  writeFileAtomically(options_.output + "/summary.json", j.dump(2) + "\n");
  throw RunInterrupted(
      interruptedMessage(run.message + " (no observables: the rig had not finished)",
                         options_.output, checkpoint_, s.stepCount()));
}

void RigSession::completed() {
  recorder_.removeCheckpoint();
}

}  // namespace graintwin::app
