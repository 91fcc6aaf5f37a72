#include "progress_line.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace graintwin::app {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long total = std::lround(seconds);
  char text[32];
  if (total >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  return text;
}

ProgressLine::ProgressLine(std::ostream& out, bool terminal, double end_time_s)
    : out_(out),
      terminal_(terminal),
      end_time_(end_time_s),
      start_(Clock::now()),
      last_print_(start_),
      interval_(terminal ? 0.25 : 5.0) {}

double ProgressLine::elapsedSeconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void ProgressLine::resumedAt(double time_s, std::int64_t steps) {
  start_time_ = time_s;
  start_steps_ = steps;
}

void ProgressLine::setPhase(const std::string& name, double start_time_s, double end_time_s,
                            double time_s, std::int64_t steps) {
  if (name == phase_ && end_time_s == end_time_) return;
  if (name != phase_) {
    start_ = Clock::now();
    start_time_ = time_s;
    start_steps_ = steps;
  }
  phase_ = name;
  phase_start_time_ = start_time_s;
  end_time_ = end_time_s;
}

std::string ProgressLine::text(double time_s, std::int64_t steps) const {
  const double elapsed = elapsedSeconds();
  const double rate = elapsed > 0 ? (steps - start_steps_) / elapsed : 0;
  const double fraction = end_time_ > 0 ? std::min(1.0, time_s / end_time_) : 1.0;
  // The share of what was left at the start that is done now.
  const double remaining = end_time_ - start_time_;
  const double done = remaining > 0 ? std::min(1.0, (time_s - start_time_) / remaining) : 1.0;
  const double eta = done > 0 ? elapsed * (1 - done) / done : NAN;
  char line[200];
  if (!phase_.empty()) {
    const double span = end_time_ - phase_start_time_;
    const double share = span > 0 ? std::clamp((time_s - phase_start_time_) / span, 0.0, 1.0) : 1.0;
    std::snprintf(line, sizeof line,
                  "sim: %s %5.1f %% (t = %.4g s of %.4g s), %lld steps, %.0f steps/s, ETA %s",
                  phase_.c_str(), 100 * share, time_s, end_time_, static_cast<long long>(steps),
                  rate, formatDuration(eta).c_str());
    return line;
  }
  std::snprintf(line, sizeof line,
                "sim: t = %.4g s of %.4g s (%5.1f %%), %lld steps, %.0f steps/s, ETA %s", time_s,
                end_time_, 100 * fraction, static_cast<long long>(steps), rate,
                formatDuration(eta).c_str());
  return line;
}

void ProgressLine::update(double time_s, std::int64_t steps) {
  const Clock::time_point now = Clock::now();
  if (std::chrono::duration<double>(now - last_print_).count() < interval_) return;
  last_print_ = now;
  const std::string line = text(time_s, steps);
  if (terminal_) {
    out_ << "\r" << line
         << std::string(last_width_ > line.size() ? last_width_ - line.size() : 0, ' ')
         << std::flush;
    last_width_ = line.size();
  } else {
    out_ << line << "\n" << std::flush;
  }
}

void ProgressLine::note(const std::string& message) {
  if (terminal_ && last_width_ > 0) {
    out_ << "\r" << std::string(last_width_, ' ') << "\r";
    last_width_ = 0;
  }
  out_ << message << "\n" << std::flush;
}

void ProgressLine::finish(double time_s, std::int64_t steps) {
  if (terminal_) {
    const std::string line = text(time_s, steps);
    out_ << "\r" << line
         << std::string(last_width_ > line.size() ? last_width_ - line.size() : 0, ' ') << "\n"
         << std::flush;
  }
}

}  // namespace graintwin::app
