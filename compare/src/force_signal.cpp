#include "force_signal.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "graintwin/compare/resample.h"
#include "graintwin/core/error.h"
#include "graintwin/core/signal_filters.h"

namespace graintwin::compare::detail {

void checkForceSignal(const TimeSeries& f, const std::string& side) {
  const InputLocation where{"", 0, 0, side + ".force_time"};
  GT_REQUIRE_INPUT(f.time.size() == f.value.size(), where, "time and value lengths differ");
  GT_REQUIRE_INPUT(f.size() >= kMinForceSamples, where,
                   std::to_string(f.size()) + " samples; at least " +
                       std::to_string(kMinForceSamples) + " are needed to align");
  for (size_t i = 1; i < f.size(); ++i)
    GT_REQUIRE_INPUT(f.time[i] > f.time[i - 1], where,
                     "times not strictly increasing at sample " + std::to_string(i));
}

TimeSeries uniformForce(const TimeSeries& force, double interval) {
  return signals::resampleUniform(averagedOver(force, interval), interval);
}

size_t baselineEnd(const TimeSeries& u) {
  constexpr size_t kMinBaseline = 16;
  const size_t before_gate =
      static_cast<size_t>(std::lower_bound(u.time.begin(), u.time.end(), 0.0) - u.time.begin());
  if (before_gate >= kMinBaseline) return before_gate;
  const size_t n = u.size();
  // Never into the rise: stop a guard before the first (median-filtered) sample that leaves
  // the first samples' level by 5 of their noise sigmas (or 1e-6 of the final rise).
  const std::vector<double> v = signals::runningMedian(u.value, 5);
  const double final =
      signals::median(std::vector<double>(v.end() - static_cast<long>(n / 10 + 1), v.end()));
  const std::span<const double> first(u.value.data(), kMinBaseline);
  const double departure =
      std::max(1e-6 * std::abs(final - v.front()), 5 * signals::robustSigma(first));
  size_t rise = 0;
  while (rise < n && std::abs(v[rise] - v.front()) <= departure) ++rise;
  constexpr size_t kGuard = 10;
  // All of the flat start (a long baseline pins its drift line; a short one extrapolated over
  // seconds can cross the threshold by itself), at most half the signal.
  return rise > kGuard + 3 ? std::min(n / 2, rise - kGuard) : 3;
}

}  // namespace graintwin::compare::detail
