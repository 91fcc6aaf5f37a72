// Small, exact signal tools used by the event detection: resampling, running median, robust
// statistics and straight-line least squares.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "graintwin/core/time_series.h"

namespace graintwin::signals {

// `series` linearly interpolated onto t0, t0 + dt, ... <= last time (t0 = first time).
TimeSeries resampleUniform(const TimeSeries& series, double dt);

// Median of the `window` (odd, >= 1) samples centred on each sample; the ends use the
// samples available (shrinking window). Removes isolated spikes, keeps steps in place.
std::vector<double> runningMedian(std::span<const double> values, int window);

double median(std::vector<double> values);
// 1.4826 x median absolute deviation: the standard deviation for Gaussian noise, robust to spikes.
double robustSigma(std::span<const double> values);

// Median of the sample intervals.
double medianInterval(std::span<const double> time);

struct LineFit {
  double slope = 0;         // value unit per x unit
  double intercept = 0;     // value at x = 0
  double slope_stderr = 0;  // standard error of the slope from the residuals
  double residual_rms = 0;  // root mean square of the residuals
  size_t points = 0;        // points used
  double at(double x) const { return intercept + slope * x; }
};

// Least-squares line through (x[i], y[i]), i in [first, last). Needs >= 2 points.
LineFit fitLine(std::span<const double> x, std::span<const double> y, size_t first, size_t last);

}  // namespace graintwin::signals
