#include <algorithm>
#include <cmath>
#include <limits>

#include "force_signal.h"
#include "graintwin/compare/force_alignment.h"
#include "graintwin/core/onset_detection.h"
#include "graintwin/core/signal_filters.h"

namespace graintwin::compare {
namespace {

// First index at or after `from` where `values` reaches `level`; values.size() when never.
size_t firstAtOrAbove(const std::vector<double>& values, size_t from, double level) {
  for (size_t i = from; i < values.size(); ++i)
    if (values[i] >= level) return i;
  return values.size();
}

double finalForce(const std::vector<double>& v) {
  const size_t tail = std::max<size_t>(3, v.size() / 10);
  return signals::median(std::vector<double>(v.end() - static_cast<long>(tail), v.end()));
}

// The steady line over [low, high] x the final force, after the arrival.
void fitSteady(const TimeSeries& u, const ForceAlignmentSettings& s, size_t arrival_index,
               PlatformAnchors& a) {
  const std::vector<double> smooth = signals::runningMedian(u.value, s.onset.median_window);
  const double rise = a.final_force - a.baseline_level;
  const size_t i0 = firstAtOrAbove(smooth, arrival_index, a.baseline_level + s.steady_low * rise);
  const size_t i1 = firstAtOrAbove(smooth, i0, a.baseline_level + s.steady_high * rise);
  if (i1 >= u.size() || i1 < i0 + 3) return;
  const signals::LineFit fit = signals::fitLine(u.time, u.value, i0, i1);
  if (!(fit.slope > 0)) return;
  a.steady_found = true;
  a.steady_slope = fit.slope;
  a.steady_slope_stderr = fit.slope_stderr;
  a.steady_start = u.time[i0];
  a.steady_end = u.time[i1 - 1];
  a.step_height = fit.at(a.arrival_time) - a.baseline_level;
  a.zero_crossing_time = (a.baseline_level - fit.intercept) / fit.slope;
  a.implied_fall_time = a.arrival_time - a.zero_crossing_time;
}

}  // namespace

PlatformAnchors measureAnchors(const TimeSeries& force, const ForceAlignmentSettings& s) {
  detail::checkForceSignal(force, "force");
  const double dt = s.sample_interval > 0 ? s.sample_interval : signals::medianInterval(force.time);
  const TimeSeries u = detail::uniformForce(force, dt);
  PlatformAnchors a;
  const size_t base_end = detail::baselineEnd(u);
  const signals::Onset onset =
      signals::detectOnset(u.value, u.time.front(), dt, base_end, base_end, s.onset);
  a.final_force = finalForce(u.value);
  if (!onset.found) return a;
  a.arrival_found = true;
  a.arrival_time = onset.time;
  a.arrival_uncertainty = onset.uncertainty;
  a.noise_sigma = onset.noise_sigma;
  a.baseline_level = onset.baseline_level;
  fitSteady(u, s, onset.index, a);
  if (a.steady_found && a.step_height > 0)
    a.onset_snr =
        a.noise_sigma > 0 ? a.step_height / a.noise_sigma : std::numeric_limits<double>::infinity();
  return a;
}

}  // namespace graintwin::compare
