// Private helpers of the force alignment: input checks and the uniform signal.
#pragma once

#include <string>

#include "graintwin/core/time_series.h"

namespace graintwin::compare::detail {

inline constexpr size_t kMinForceSamples = 20;

// InputError at `<side>.force_time` unless >= 20 samples, equal lengths, increasing times.
void checkForceSignal(const TimeSeries& force, const std::string& side);

// The signal on a uniform base of `interval` (linear interpolation, after averagedOver()) from
// its first sample.
TimeSeries uniformForce(const TimeSeries& force, double interval);

// Samples of the baseline on a uniform signal with t = 0 at the gate: those before t = 0 when
// there are >= 16 of them, else the flat start: up to 10 samples before the signal first
// leaves its start by 5 noise sigmas of its first 16 samples, at most half the signal.
size_t baselineEnd(const TimeSeries& uniform);

}  // namespace graintwin::compare::detail
