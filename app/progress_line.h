// Progress of a run on stderr: on a terminal one line updated in place (simulated time,
// steps/s, ETA); otherwise a plain line every few seconds of wall time (logs, CI).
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
};

// "1:02:03" or "2:03" for a duration in seconds.
std::string formatDuration(double seconds);

}  // namespace graintwin::app
