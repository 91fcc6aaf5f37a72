#include "cross_correlation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "graintwin/compare/resample.h"
#include "graintwin/core/signal_filters.h"

namespace graintwin::compare::detail {
namespace {

constexpr double kMaxPeakToSidelobe = 1000;  // reported when no other local maximum exists
constexpr long kMaxFullLags = 2000;          // above: a coarse pass first

long floorDiv(long a, long b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

size_t argMax(const std::vector<double>& c) {
  return static_cast<size_t>(std::max_element(c.begin(), c.end()) - c.begin());
}

// Means of consecutive blocks of k samples (the last block may be shorter).
std::vector<double> blockMeans(const std::vector<double>& v, long k) {
  if (k <= 1) return v;
  std::vector<double> out;
  for (size_t i = 0; i < v.size(); i += static_cast<size_t>(k)) {
    const size_t end = std::min(v.size(), i + static_cast<size_t>(k));
    double sum = 0;
    for (size_t j = i; j < end; ++j) sum += v[j];
    out.push_back(sum / static_cast<double>(end - i));
  }
  return out;
}

// Pearson correlation of a[i] with b[i - lag] over their overlap.
double correlationAt(const std::vector<double>& a, const std::vector<double>& b, long lag) {
  const long na = static_cast<long>(a.size()), nb = static_cast<long>(b.size());
  const long i0 = std::max(0L, lag), i1 = std::min(na, nb + lag);
  if (i1 - i0 < 3) return 0;
  double ma = 0, mb = 0;
  for (long i = i0; i < i1; ++i) {
    ma += a[i];
    mb += b[i - lag];
  }
  ma /= static_cast<double>(i1 - i0);
  mb /= static_cast<double>(i1 - i0);
  double ab = 0, aa = 0, bb = 0;
  for (long i = i0; i < i1; ++i) {
    const double da = a[i] - ma, db = b[i - lag] - mb;
    ab += da * db;
    aa += da * da;
    bb += db * db;
  }
  return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0;
}

// The correlation at every lag in [lo, hi].
std::vector<double> correlationCurve(const std::vector<double>& a, const std::vector<double>& b,
                                     long lo, long hi) {
  std::vector<double> c;
  c.reserve(static_cast<size_t>(hi - lo + 1));
  for (long lag = lo; lag <= hi; ++lag) c.push_back(correlationAt(a, b, lag));
  return c;
}

// Peak over the highest other local maximum outside the peak's main lobe (the contiguous lags
// where the correlation stays above half the peak).
double peakToSidelobe(const std::vector<double>& c, size_t peak) {
  const double half = 0.5 * c[peak];
  size_t lo = peak, hi = peak;
  while (lo > 0 && c[lo - 1] > half) --lo;
  while (hi + 1 < c.size() && c[hi + 1] > half) ++hi;
  double side = -std::numeric_limits<double>::infinity();
  for (size_t k = 1; k + 1 < c.size(); ++k) {
    if (k >= lo && k <= hi) continue;
    if (c[k] >= c[k - 1] && c[k] >= c[k + 1]) side = std::max(side, c[k]);
  }
  if (!(side > c[peak] / kMaxPeakToSidelobe)) return kMaxPeakToSidelobe;
  return c[peak] / side;
}

// Gauss-Newton standard uncertainty of the shift: sqrt(mean r^2 / sum (dF_sim/dt)^2) over the
// overlap of the experiment and the shifted simulation.
double shiftUncertainty(const TimeSeries& e, const TimeSeries& s, double shift, double dt,
                        size_t smooth) {
  const TimeSeries shifted = shiftedInTime(s, shift);
  const TimeBase base = commonTimeBase(e, shifted, dt);
  if (base.count < 3) return std::numeric_limits<double>::infinity();
  const TimeSeries ea = resampleOnto(e, base), sa = resampleOnto(shifted, base);
  const std::vector<double> ds = derivative(movingAverage(sa.value, smooth), dt);
  double rr = 0, dd = 0;
  for (size_t k = 0; k < base.count; ++k) {
    const double r = ea.value[k] - sa.value[k];
    rr += r * r;
    dd += ds[k] * ds[k];
  }
  if (!(dd > 0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(rr / static_cast<double>(base.count) / dd);
}

// max(dF/dt, 0): the arrival is an upward step, the end of the flow (the impact stops) a
// downward one whose time depends on the mass and the flow rate, which differ between the
// sides; left in, it makes a second correlation peak competing with the arrival's.
std::vector<double> risingPart(std::vector<double> d) {
  for (double& v : d) v = std::max(v, 0.0);
  return d;
}

}  // namespace

std::vector<double> movingAverage(const std::vector<double>& v, size_t window) {
  const long half = static_cast<long>(window / 2), n = static_cast<long>(v.size());
  std::vector<double> prefix(v.size() + 1, 0.0);
  for (size_t i = 0; i < v.size(); ++i) prefix[i + 1] = prefix[i] + v[i];
  std::vector<double> out(v.size());
  for (long i = 0; i < n; ++i) {
    const long a = std::max(0L, i - half), b = std::min(n, i + half + 1);
    out[i] = (prefix[b] - prefix[a]) / static_cast<double>(b - a);
  }
  return out;
}

std::vector<double> derivative(const std::vector<double>& v, double dt) {
  const size_t n = v.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  d[0] = (v[1] - v[0]) / dt;
  d[n - 1] = (v[n - 1] - v[n - 2]) / dt;
  for (size_t i = 1; i + 1 < n; ++i) d[i] = (v[i + 1] - v[i - 1]) / (2 * dt);
  return d;
}

ShiftEstimate crossCorrelationShift(const TimeSeries& e, const TimeSeries& s, double dt,
                                    const ForceAlignmentSettings& settings, double centre) {
  ShiftEstimate est;
  est.method = "cross-correlation";
  const size_t smooth =
      settings.smoothing > 0 ? 2 * static_cast<size_t>(settings.smoothing / dt / 2) + 1 : 5;
  // Running median first (impact spikes out, steps kept in place), then the moving average.
  const int median = settings.onset.median_window;
  auto prepared = [&](const TimeSeries& f) {
    return risingPart(
        derivative(movingAverage(signals::runningMedian(f.value, median), smooth), dt));
  };
  const std::vector<double> a = prepared(e), b = prepared(s);
  const double shorter = std::min(e.time.back() - e.time.front(), s.time.back() - s.time.front());
  const double max_shift = settings.max_shift > 0 ? settings.max_shift : shorter / 4;
  // shift = (e0 - s0) + lag dt: experiment sample i pairs with simulation sample i - lag.
  const double offset = e.time.front() - s.time.front();
  const long lag_lo = static_cast<long>(std::ceil((centre - max_shift - offset) / dt));
  const long lag_hi = static_cast<long>(std::floor((centre + max_shift - offset) / dt));
  if (lag_hi - lag_lo < 2) {
    est.note = "the search range holds fewer than 3 lags";
    return est;
  }
  // Coarse pass on block means when the range is long (cost lags x samples), then the full
  // resolution around the coarse peak; the peak-to-sidelobe ratio is the coarse curve's, which
  // spans the whole range.
  const long k =
      (lag_hi - lag_lo + 1) > kMaxFullLags ? (lag_hi - lag_lo + 1) / (kMaxFullLags / 2) : 1;
  const long coarse_lo = floorDiv(lag_lo, k), coarse_hi = -floorDiv(-lag_hi, k);
  const std::vector<double> coarse =
      correlationCurve(blockMeans(a, k), blockMeans(b, k), coarse_lo, coarse_hi);
  const size_t coarse_peak = argMax(coarse);
  est.conditioning = peakToSidelobe(coarse, coarse_peak);
  const bool at_edge = coarse_peak == 0 || coarse_peak + 1 == coarse.size();
  const long coarse_lag = (coarse_lo + static_cast<long>(coarse_peak)) * k;
  const long fine_lo = k == 1 ? lag_lo : std::max(lag_lo, coarse_lag - 2 * k);
  const long fine_hi = k == 1 ? lag_hi : std::min(lag_hi, coarse_lag + 2 * k);
  const std::vector<double> c = k == 1 ? coarse : correlationCurve(a, b, fine_lo, fine_hi);
  const size_t peak = argMax(c);
  double frac = 0;  // parabola through the peak and its neighbours
  if (peak > 0 && peak + 1 < c.size()) {
    const double den = c[peak - 1] - 2 * c[peak] + c[peak + 1];
    if (den < 0) frac = std::clamp(0.5 * (c[peak - 1] - c[peak + 1]) / den, -0.5, 0.5);
  }
  est.shift = offset + (static_cast<double>(fine_lo + static_cast<long>(peak)) + frac) * dt;
  est.peak_correlation = c[peak];
  // A sampled step places its event only within a sample on each side (uniform: dt / sqrt(12)
  // each), whatever the fit's residuals say.
  est.uncertainty = std::max(shiftUncertainty(e, s, est.shift, dt, smooth), dt / std::sqrt(6.0));
  est.valid = c[peak] > 0 && est.conditioning >= settings.min_peak_to_sidelobe &&
              std::isfinite(est.uncertainty);
  if (at_edge) {
    est.valid = false;
    est.note = "the correlation peaks at the edge of the search range";
  } else if (!est.valid) {
    est.note = "ambiguous peak: peak-to-sidelobe ratio below the minimum";
  }
  return est;
}

}  // namespace graintwin::compare::detail
