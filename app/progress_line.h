// Progress of a run on stderr: on a terminal one line updated in place (simulated time,
// steps/s, ETA); otherwise a plain line every few seconds of wall time (logs, CI). A run of
// several phases (a rig's fill, slump...) names the phase and shows its own share and ETA
// ("sim: fill 40.0 % (t = 0.12 s of 0.3 s), ...").
#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace graintwin::app {

class ProgressLine {
 public:
  // `terminal`: update in place; `end_time_s`: the simulated time the run aims for.
  ProgressLine(std::ostream& out, bool terminal, double end_time_s);
  // A resumed run: steps/s and the ETA count from this time [s] and step on.
  void resumedAt(double time_s, std::int64_t steps);
  // A run's phase `name` spanning [start_time_s, end_time_s] of simulated time, entered (or
  // resumed) at `time_s`, `steps`: the line names it and counts its rate and ETA from there.
  // Cheap to call for every update: only a new name (or end time) changes anything.
  void setPhase(const std::string& name, double start_time_s, double end_time_s, double time_s,
                std::int64_t steps);
  // Cheap to call every step: prints only when the last print is old enough.
  void update(double time_s, std::int64_t steps);
  // A message of its own line (on a terminal, the in-place line is cleared first and redrawn at
  // the next update).
  void note(const std::string& message);
  // Ends the in-place line (if any).
  void finish(double time_s, std::int64_t steps);
  double elapsedSeconds() const;

 private:
  std::string text(double time_s, std::int64_t steps) const;
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  bool terminal_;
  double end_time_;
  double start_time_ = 0;        // s
  std::int64_t start_steps_ = 0;
  Clock::time_point start_, last_print_;
  double interval_;  // s of wall time between prints
  size_t last_width_ = 0;
  std::string phase_;            // "" for a one-phase run
  double phase_start_time_ = 0;  // s, the phase's start
};

// "1:02:03" or "2:03" for a duration in seconds.
std::string formatDuration(double seconds);

}  // namespace graintwin::app
