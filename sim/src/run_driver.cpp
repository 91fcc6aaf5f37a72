#include "graintwin/sim/run_driver.h"

#include <algorithm>

#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

namespace {

std::string phaseList(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return "(" + list + ")";
}

}  // namespace

std::string runStatePhase(const std::string& run_state) {
  try {
    StateBytesReader r(run_state, "");
    std::vector<std::string> names;
    std::uint64_t phase = 0;
    r.strings(names);
    r.pod(phase);
    return phase < names.size() ? names[phase] : "";
  } catch (const InputError&) {
    return "";
  }
}

RunControl withRigProgress(
    const RunControl& control, std::int64_t every,
    std::function<void(const Simulation&, const PhaseProgress&)> rig_progress) {
  RunControl c = control;
  c.progress_every = every;
  c.progress = [app = control.progress, rig = std::move(rig_progress)](const Simulation& s,
                                                                       const PhaseProgress& p) {
    if (rig) rig(s, p);
    if (app) app(s, p);
  };
  return c;
}

RunDriver::RunDriver(std::vector<RunPhase> phases, PhaseState state)
    : phases_(std::move(phases)), state_(std::move(state)) {
  GT_ASSERT(!phases_.empty());
}

const std::string& RunDriver::phaseName() const {
  return phases_[std::min(phase_, phases_.size() - 1)].name;
}

DriverStop RunDriver::run(Simulation& s, const RunControl& control) {
  last_checkpoint_ = std::chrono::steady_clock::now();
  if (control.resume) {
    restore(control.resume(s), control.checkpoint_path);
    resumed_step_ = s.stepCount();
  }
  for (; phase_ < phases_.size(); ++phase_) {
    const RunPhase& p = phases_[phase_];
    if (!begun_) {
      phase_start_ = s.time();
      if (p.begin) p.begin(s);
      begun_ = true;
    }
    if (!stepPhase(s, control)) return DriverStop::interrupted;
    report(s, control, true);
    if (p.finish) p.finish(s);
    begun_ = false;
  }
  return DriverStop::completed;
}

bool RunDriver::stepPhase(Simulation& s, const RunControl& control) {
  const RunPhase& p = phases_[phase_];
  const std::int64_t every = std::max<std::int64_t>(1, control.progress_every);
  const bool periodic = control.checkpoint && control.checkpoint_every_s > 0;
  while (s.time() + 0.5 * s.dt() < p.end_time(s)) {
    if (control.stop_requested && control.stop_requested()) {
      maybeCheckpoint(s, control, "stop");
      return false;
    }
    s.step();
    const bool done = p.done && p.done(s);
    if (s.stepCount() % every == 0) report(s, control, false);
    if (done) return true;
    if (periodic &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_)
                .count() >= control.checkpoint_every_s)
      maybeCheckpoint(s, control, "periodic");
  }
  return true;
}

void RunDriver::report(const Simulation& s, const RunControl& control, bool phase_end) const {
  if (!control.progress) return;
  PhaseProgress p;
  p.phase = phases_[phase_].name;
  p.index = phase_;
  p.count = phases_.size();
  p.start_time = phase_start_;
  p.end_time = phases_[phase_].end_time(s);
  const double span = p.end_time - p.start_time;
  p.fraction = span > 0 ? std::clamp((s.time() - p.start_time) / span, 0.0, 1.0) : 1.0;
  if (phase_end) p.fraction = 1;
  p.phase_end = phase_end;
  control.progress(s, p);
}

void RunDriver::maybeCheckpoint(Simulation& s, const RunControl& control, const char* why) {
  if (!control.checkpoint) return;
  last_checkpoint_ = std::chrono::steady_clock::now();
  if (s.stepCount() == last_checkpoint_step_) return;
  control.checkpoint(s, runState(), why);
  last_checkpoint_step_ = s.stepCount();
}

std::string RunDriver::runState() const {
  StateBytesWriter w;
  std::vector<std::string> names;
  for (const auto& p : phases_) names.push_back(p.name);
  w.strings(names);
  w.pod<std::uint64_t>(phase_);
  w.pod<std::uint8_t>(begun_ ? 1 : 0);
  w.pod(phase_start_);
  StateBytesWriter rig;
  if (state_.save) state_.save(rig);
  w.str(rig.bytes());
  return w.bytes();
}

void RunDriver::restore(const std::string& run_state, const std::string& source) {
  StateBytesReader r(run_state, source);
  std::vector<std::string> names, ours;
  r.strings(names);
  for (const auto& p : phases_) ours.push_back(p.name);
  if (names != ours)
    GT_INPUT_ERROR((InputLocation{source, 0, 0, "run state"}),
                   "the checkpoint is of a run with the phases " + phaseList(names) +
                       ", this run has " + phaseList(ours) +
                       "; run without --resume to start "
                       "afresh");
  std::uint64_t phase = 0;
  std::uint8_t begun = 0;
  r.pod(phase);
  r.pod(begun);
  r.pod(phase_start_);
  if (phase >= phases_.size()) r.fail("phase index " + std::to_string(phase) + " out of range");
  std::string rig;
  r.str(rig);
  r.end();
  phase_ = static_cast<size_t>(phase);
  begun_ = begun != 0;
  StateBytesReader rig_reader(rig, source);
  if (state_.load) state_.load(rig_reader);
  rig_reader.end();
}

}  // namespace graintwin::sim
