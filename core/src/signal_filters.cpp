#include "graintwin/core/signal_filters.h"

#include <algorithm>
#include <cmath>

#include "graintwin/core/error.h"

namespace graintwin::signals {

TimeSeries resampleUniform(const TimeSeries& series, double dt) {
  GT_ASSERT(dt > 0 && !series.empty());
  TimeSeries out;
  out.name = series.name;
  out.unit = series.unit;
  const double t0 = series.time.front();
  const double span = series.time.back() - t0;
  const size_t n = static_cast<size_t>(std::floor(span / dt * (1 + 1e-12))) + 1;
  out.time.reserve(n);
  out.value.reserve(n);
  size_t j = 0;
  for (size_t i = 0; i < n; ++i) {
    const double t = t0 + static_cast<double>(i) * dt;
    while (j + 1 < series.size() && series.time[j + 1] < t) ++j;
    double v;
    if (j + 1 >= series.size() || t <= series.time[j]) {
      v = series.value[j];
    } else {
      const double w = (t - series.time[j]) / (series.time[j + 1] - series.time[j]);
      v = series.value[j] + w * (series.value[j + 1] - series.value[j]);
    }
    out.push(t, v);
  }
  return out;
}

std::vector<double> runningMedian(std::span<const double> values, int window) {
  GT_ASSERT(window >= 1 && window % 2 == 1);
  const size_t n = values.size();
  const size_t half = static_cast<size_t>(window / 2);
  std::vector<double> out(n);
  std::vector<double> scratch;
  scratch.reserve(static_cast<size_t>(window));
  for (size_t i = 0; i < n; ++i) {
    const size_t lo = i >= half ? i - half : 0;
    const size_t hi = std::min(n, i + half + 1);
    scratch.assign(values.begin() + lo, values.begin() + hi);
    auto mid = scratch.begin() + scratch.size() / 2;
    std::nth_element(scratch.begin(), mid, scratch.end());
    if (scratch.size() % 2 == 1) {
      out[i] = *mid;
    } else {
      const double upper = *mid;
      const double lower = *std::max_element(scratch.begin(), mid);
      out[i] = 0.5 * (lower + upper);
    }
  }
  return out;
}

double median(std::vector<double> values) {
  GT_ASSERT(!values.empty());
  auto mid = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(values.begin(), mid));
}

double robustSigma(std::span<const double> values) {
  if (values.size() < 2) return 0;
  const double m = median(std::vector<double>(values.begin(), values.end()));
  std::vector<double> deviation(values.size());
  for (size_t i = 0; i < values.size(); ++i) deviation[i] = std::abs(values[i] - m);
  return 1.4826 * median(std::move(deviation));
}

double medianInterval(std::span<const double> time) {
  GT_ASSERT(time.size() >= 2);
  std::vector<double> d(time.size() - 1);
  for (size_t i = 1; i < time.size(); ++i) d[i - 1] = time[i] - time[i - 1];
  return median(std::move(d));
}

LineFit fitLine(std::span<const double> x, std::span<const double> y, size_t first, size_t last) {
  GT_ASSERT(last <= x.size() && last <= y.size() && last >= first + 2);
  const double n = static_cast<double>(last - first);
  // Centre on the means for accuracy.
  double mx = 0, my = 0;
  for (size_t i = first; i < last; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0, sxy = 0;
  for (size_t i = first; i < last; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  LineFit fit;
  fit.points = last - first;
  fit.slope = sxx > 0 ? sxy / sxx : 0;
  fit.intercept = my - fit.slope * mx;
  double sse = 0;
  for (size_t i = first; i < last; ++i) {
    const double r = y[i] - fit.at(x[i]);
    sse += r * r;
  }
  fit.residual_rms = std::sqrt(sse / n);
  fit.slope_stderr = (n > 2 && sxx > 0) ? std::sqrt(sse / (n - 2) / sxx) : 0;
  return fit;
}

}  // namespace graintwin::signals
