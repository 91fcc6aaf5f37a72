// Putting two signals on one time base: linear interpolation between neighbouring samples (no
// extrapolation: a common base covers only the span both signals cover).
#pragma once

#include <cstddef>
#include <optional>

#include "graintwin/core/time_series.h"

namespace graintwin::compare {

// A uniform time base t_k = start + k * interval, k = 0 .. count-1.
struct TimeBase {
  double start = 0;     // s
  double interval = 0;  // s, > 0
  size_t count = 0;     // samples
  double time(size_t k) const { return start + static_cast<double>(k) * interval; }
  double end() const { return count ? time(count - 1) : start; }
};

// Value of `series` at time t by linear interpolation between the two samples around t;
// nullopt outside [first time, last time]. `series` must have strictly increasing times.
std::optional<double> interpolateAt(const TimeSeries& series, double t);

// `series` on `base` by linear interpolation; throws graintwin::Error when `base` reaches
// outside the series' span.
TimeSeries resampleOnto(const TimeSeries& series, const TimeBase& base);

// Anti-aliasing before resampling onto a coarser base: when the series is sampled finer than
// `interval` (median sample interval below interval / 1.5), each sample replaced by the mean
// of the samples within +- interval / 2 of it; otherwise the series unchanged.
TimeSeries averagedOver(const TimeSeries& series, double interval);

// The same series with `shift` (s) added to every time.
TimeSeries shiftedInTime(const TimeSeries& series, double shift);

// The base with `interval` covering the overlap [max(first), min(last)] of both series, starting
// at the overlap's start (count 0 when they do not overlap by at least two samples).
TimeBase commonTimeBase(const TimeSeries& a, const TimeSeries& b, double interval);

// Median sample interval of a series (s); 0 for fewer than two samples.
double medianSampleInterval(const TimeSeries& series);

}  // namespace graintwin::compare
