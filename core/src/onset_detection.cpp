#include "graintwin/core/onset_detection.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "graintwin/core/error.h"
#include "graintwin/core/signal_filters.h"

namespace graintwin::signals {

namespace {

// Prefix sums for O(1) straight-line fits of d against the index over any range.
struct PrefixSums {
  std::vector<double> n, x, xx, y, xy, yy;
  explicit PrefixSums(std::span<const double> d) {
    const size_t size = d.size() + 1;
    for (auto* v : {&n, &x, &xx, &y, &xy, &yy}) v->assign(size, 0.0);
    for (size_t i = 0; i < d.size(); ++i) {
      const double xi = static_cast<double>(i);
      n[i + 1] = n[i] + 1;
      x[i + 1] = x[i] + xi;
      xx[i + 1] = xx[i] + xi * xi;
      y[i + 1] = y[i] + d[i];
      xy[i + 1] = xy[i] + xi * d[i];
      yy[i + 1] = yy[i] + d[i] * d[i];
    }
  }
  // Sum of squared residuals of the best line over [a, b).
  double lineSse(size_t a, size_t b) const {
    const double cn = n[b] - n[a];
    if (cn < 1) return 0;
    const double sx = x[b] - x[a], sy = y[b] - y[a];
    const double sxx = xx[b] - xx[a] - sx * sx / cn;
    const double sxy = xy[b] - xy[a] - sx * sy / cn;
    const double syy = yy[b] - yy[a] - sy * sy / cn;
    const double sse = sxx > 0 ? syy - sxy * sxy / sxx : syy;
    return std::max(0.0, sse);
  }
  double sumSquares(size_t a, size_t b) const { return yy[b] - yy[a]; }
};

}  // namespace

Onset detectOnset(std::span<const double> values, double t0, double dt, size_t baseline_end,
                  size_t search_from, const OnsetSettings& settings) {
  GT_ASSERT(dt > 0 && settings.median_window >= 1 && settings.median_window % 2 == 1);
  Onset onset;
  const size_t n = values.size();
  baseline_end = std::min(baseline_end, n);
  search_from = std::max(search_from, baseline_end);
  if (baseline_end < 3 || search_from >= n) return onset;

  const std::vector<double> filtered = runningMedian(values, settings.median_window);
  std::vector<double> time(n);
  for (size_t i = 0; i < n; ++i) time[i] = t0 + static_cast<double>(i) * dt;

  // Baseline line through the filtered baseline; sigmas of the raw and filtered residuals.
  const LineFit baseline = fitLine(time, filtered, 0, baseline_end);
  std::vector<double> raw_residual(baseline_end), filtered_residual(baseline_end);
  for (size_t i = 0; i < baseline_end; ++i) {
    raw_residual[i] = values[i] - baseline.at(time[i]);
    filtered_residual[i] = filtered[i] - baseline.at(time[i]);
  }
  double scale = 0;
  for (double v : values) scale = std::max(scale, std::abs(v));
  const double floor_sigma = std::max(scale * 1e-12, std::numeric_limits<double>::min());
  onset.noise_sigma = std::max(robustSigma(raw_residual), floor_sigma);
  const double filtered_sigma = std::max(robustSigma(filtered_residual), floor_sigma);
  onset.threshold = settings.threshold_sigma * std::max(filtered_sigma, 0.5 * onset.noise_sigma);
  onset.baseline_drift = baseline.slope;
  onset.baseline_samples = baseline_end;

  std::vector<double> d(n);
  for (size_t i = 0; i < n; ++i) d[i] = filtered[i] - baseline.at(time[i]);

  // Detection: the first run of `persistence` samples above the threshold.
  const size_t persistence = static_cast<size_t>(std::max(1, settings.persistence));
  size_t detected = n, run = 0;
  for (size_t i = search_from; i < n; ++i) {
    run = d[i] > onset.threshold ? run + 1 : 0;
    if (run == persistence) {
      detected = i + 1 - persistence;
      break;
    }
  }
  if (detected == n) return onset;

  // Refinement window: back to where the filtered signal last sat at or below the baseline,
  // plus a margin; forward by refine_after samples.
  const size_t margin = static_cast<size_t>(2 * settings.median_window + settings.persistence);
  size_t last_low = detected;
  while (last_low > search_from && d[last_low - 1] > 0) --last_low;
  const size_t lo = last_low > search_from + margin ? last_low - margin : search_from;
  const size_t hi =
      std::min(n, detected + persistence + static_cast<size_t>(std::max(settings.refine_after, 4)));
  const std::span<const double> window(d.data() + lo, hi - lo);
  const PrefixSums sums(window);
  // Onset candidate k (window index): samples before k at the baseline (0), from k on a line.
  const size_t k_last = std::min(detected - lo + 1, window.size() - 2);
  std::vector<double> sse(k_last + 1, std::numeric_limits<double>::infinity());
  size_t best = 1;
  for (size_t k = 1; k <= k_last; ++k) {
    sse[k] = sums.sumSquares(0, k) + sums.lineSse(k, window.size());
    if (sse[k] < sse[best]) best = k;
  }
  // One-sigma interval: candidates whose error exceeds the best by at most sigma^2.
  const double allowance = filtered_sigma * filtered_sigma;
  size_t k_min = best, k_max = best;
  for (size_t k = 1; k <= k_last; ++k)
    if (sse[k] - sse[best] <= allowance) {
      k_min = std::min(k_min, k);
      k_max = std::max(k_max, k);
    }
  const double half_width = static_cast<double>(std::max(k_max - best, best - k_min)) * dt;

  onset.found = true;
  onset.index = lo + best;
  onset.time = time[onset.index] - 0.5 * dt;
  onset.uncertainty = std::sqrt(half_width * half_width + dt * dt / 12.0);
  onset.baseline_level = baseline.at(onset.time);
  return onset;
}

}  // namespace graintwin::signals
