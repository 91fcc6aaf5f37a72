#include "graintwin/compare/resample.h"

#include <algorithm>
#include <cmath>

#include "graintwin/core/error.h"
#include "graintwin/core/signal_filters.h"

namespace graintwin::compare {

std::optional<double> interpolateAt(const TimeSeries& s, double t) {
  if (s.empty() || t < s.time.front() || t > s.time.back()) return std::nullopt;
  auto it = std::upper_bound(s.time.begin(), s.time.end(), t);
  if (it == s.time.end()) return s.value.back();
  const size_t k = static_cast<size_t>(it - s.time.begin());  // s.time[k] > t >= s.time[k-1]
  const double t0 = s.time[k - 1], t1 = s.time[k];
  const double w = (t - t0) / (t1 - t0);
  return s.value[k - 1] + w * (s.value[k] - s.value[k - 1]);
}

TimeSeries resampleOnto(const TimeSeries& s, const TimeBase& base) {
  TimeSeries out{s.name, s.unit, {}, {}};
  out.time.reserve(base.count);
  out.value.reserve(base.count);
  for (size_t k = 0; k < base.count; ++k) {
    const double t = base.time(k);
    const auto v = interpolateAt(s, t);
    if (!v)
      throw Error("resampleOnto: time " + std::to_string(t) + " s outside '" + s.name + "'",
                  GT_CODE_LOCATION);
    out.push(t, *v);
  }
  return out;
}

TimeSeries averagedOver(const TimeSeries& s, double interval) {
  if (s.size() < 3 || !(medianSampleInterval(s) < interval / 1.5)) return s;
  TimeSeries out = s;
  std::vector<double> prefix(s.size() + 1, 0.0);
  for (size_t i = 0; i < s.size(); ++i) prefix[i + 1] = prefix[i] + s.value[i];
  size_t lo = 0, hi = 0;  // window [lo, hi) of samples within +- interval / 2
  for (size_t i = 0; i < s.size(); ++i) {
    while (s.time[lo] < s.time[i] - interval / 2) ++lo;
    while (hi < s.size() && s.time[hi] <= s.time[i] + interval / 2) ++hi;
    out.value[i] = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
  }
  return out;
}

TimeSeries shiftedInTime(const TimeSeries& s, double shift) {
  TimeSeries out = s;
  for (double& t : out.time) t += shift;
  return out;
}

TimeBase commonTimeBase(const TimeSeries& a, const TimeSeries& b, double interval) {
  GT_ASSERT(interval > 0);
  TimeBase base{0, interval, 0};
  if (a.size() < 2 || b.size() < 2) return base;
  const double lo = std::max(a.time.front(), b.time.front());
  const double hi = std::min(a.time.back(), b.time.back());
  base.start = lo;
  if (hi <= lo) return base;
  // A hair of tolerance so that an end exactly on the grid is kept despite rounding.
  const double n = std::floor((hi - lo) / interval * (1 + 1e-12));
  base.count = n >= 1 ? static_cast<size_t>(n) + 1 : 0;
  while (base.count > 0 && base.end() > hi) --base.count;
  return base;
}

double medianSampleInterval(const TimeSeries& s) {
  return s.size() < 2 ? 0.0 : signals::medianInterval(s.time);
}

}  // namespace graintwin::compare
