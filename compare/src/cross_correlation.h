// Private: the dF/dt cross-correlation estimate of the force alignment.
#pragma once

#include "graintwin/compare/force_alignment.h"

namespace graintwin::compare::detail {

// `e`, `s`: the two signals on uniform bases of the same interval `dt`; shifts searched within
// `centre` (s) +- the settings' range.
ShiftEstimate crossCorrelationShift(const TimeSeries& e, const TimeSeries& s, double dt,
                                    const ForceAlignmentSettings& settings, double centre);

// Moving average over `window` samples (odd; the ends use the samples available).
std::vector<double> movingAverage(const std::vector<double>& v, size_t window);
// Central differences (one-sided at the ends) of samples `dt` apart.
std::vector<double> derivative(const std::vector<double>& v, double dt);

}  // namespace graintwin::compare::detail
