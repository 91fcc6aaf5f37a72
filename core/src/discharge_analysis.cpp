#include "graintwin/core/discharge_analysis.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "graintwin/core/error.h"
#include "graintwin/core/signal_filters.h"

namespace graintwin::signals {

namespace {

constexpr size_t kMinSamples = 32;
constexpr size_t kMaxUpsampling = 16;  // resampled samples per logged sample, at most
constexpr size_t kMinBaseline = 16;    // samples

std::string fmt(double v, const char* unit) {
  std::ostringstream s;
  s.precision(6);
  s << v << " " << unit;
  return s.str();
}

// First time at or after index `from` at which `values` reaches `level`, interpolated between
// samples; nullopt when never.
std::optional<double> firstCrossing(const std::vector<double>& values,
                                    const std::vector<double>& time, size_t from, double level) {
  for (size_t i = std::max<size_t>(from, 1); i < values.size(); ++i) {
    if (values[i] < level) continue;
    if (values[i - 1] >= level) return time[i];
    const double w = (level - values[i - 1]) / (values[i] - values[i - 1]);
    return time[i - 1] + w * (time[i] - time[i - 1]);
  }
  return std::nullopt;
}

size_t indexAtOrAfter(const std::vector<double>& time, double t) {
  return static_cast<size_t>(std::lower_bound(time.begin(), time.end(), t) - time.begin());
}

// The signal on a uniform time base; refuses rates that would blow it up.
TimeSeries uniformSignal(const TimeSeries& force, const DischargeSettings& settings,
                         DischargeResult& out) {
  if (force.size() < kMinSamples)
    GT_INPUT_ERROR((InputLocation{"", 0, 0, "force_time"}),
                   "the load-cell signal has " + std::to_string(force.size()) +
                       " samples; at least " + std::to_string(kMinSamples) + " are needed");
  const double logged_interval = medianInterval(force.time);
  const double dt = settings.sample_interval > 0 ? settings.sample_interval : logged_interval;
  const double span = force.time.back() - force.time.front();
  if (!(span / dt <= static_cast<double>(kMaxUpsampling * force.size())))
    GT_INPUT_ERROR((InputLocation{"", 0, 0, "load_cell.sampling_rate_hz"}),
                   "the sampling rate gives " + fmt(span / dt, "samples") + " over " +
                       fmt(span, "s") + " from " + std::to_string(force.size()) +
                       " logged samples; check the rate");
  if (settings.sample_interval > 0 && std::abs(logged_interval / dt - 1) > 0.01)
    out.warnings.push_back("the logged samples are " + fmt(logged_interval, "s") +
                           " apart, not the stated " + fmt(dt, "s"));
  out.sample_interval = dt;
  return resampleUniform(force, dt);
}

// Index of the first sample at or after the stated gate opening (0 when not stated).
size_t gateIndex(const TimeSeries& f, const DischargeSettings& settings) {
  if (!settings.gate_open_time) return 0;
  const double gate = *settings.gate_open_time;
  if (gate < f.time.front() || gate > f.time.back())
    GT_INPUT_ERROR((InputLocation{"", 0, 0, "events.gate_open_time_s"}),
                   "the gate opening " + fmt(gate, "s") + " lies outside the recording (" +
                       fmt(f.time.front(), "s") + " to " + fmt(f.time.back(), "s") + ")");
  return indexAtOrAfter(f.time, gate);
}

// The gate opening: stated, estimated from the arrival and the free fall, or the first sample.
void placeGate(const TimeSeries& f, const DischargeSettings& settings, DischargeResult& out) {
  if (settings.gate_open_time) {
    out.gate_open_time = *settings.gate_open_time;
    out.gate_open_source = "manifest";
  } else if (out.arrival.found && settings.drop_height > 0) {
    out.gate_open_time = out.arrival.time - std::sqrt(2 * settings.drop_height / settings.gravity);
    out.gate_open_source = "estimated: arrival minus free-fall time sqrt(2 h / g)";
    out.warnings.push_back(
        "no gate-opening time in the manifest: estimated from the arrival and the free-fall "
        "time, so arrival_time_s is not measured");
  } else {
    out.gate_open_time = f.time.front();
    out.gate_open_source = "unknown: first sample";
    out.warnings.push_back(
        "no gate-opening time in the manifest: times are from the first sample, and "
        "arrival_time_s is not measured");
  }
}

// Tare: median of the samples before the gate (or the baseline) and before the arrival.
void tare(const TimeSeries& f, size_t tare_end, const DischargeSettings& settings,
          DischargeResult& out) {
  const size_t guard = static_cast<size_t>(settings.onset.median_window);
  if (out.arrival.found)
    tare_end = std::min(tare_end, out.arrival.index > guard ? out.arrival.index - guard : 0);
  if (tare_end < 1) {
    out.warnings.push_back("no samples before the event to tare on: no tare applied");
    return;
  }
  out.tare_offset = median(std::vector<double>(f.value.begin(), f.value.begin() + tare_end));
  out.tare_samples = tare_end;
  out.tare_window_start = f.time.front();
  out.tare_window_end = f.time[tare_end - 1];
  const double duration = f.time.back() - f.time.front();
  if (std::abs(out.arrival.baseline_drift) * duration > 3 * out.arrival.noise_sigma)
    out.warnings.push_back("the baseline drifts by " + fmt(out.arrival.baseline_drift, "N/s") +
                           "; the tare is the level before the event");
}

// force_time and mass_time: t = 0 at the gate, tared.
void buildSeries(const TimeSeries& f, double gravity, DischargeResult& out) {
  out.force_time = {"force_time", "N", {}, {}};
  out.mass_time = {"discharged_mass", "kg", {}, {}};
  const size_t n = f.size();
  for (auto* series : {&out.force_time, &out.mass_time}) {
    series->time.resize(n);
    series->value.resize(n);
  }
  for (size_t i = 0; i < n; ++i) {
    const double time = f.time[i] - out.gate_open_time;
    const double value = f.value[i] - out.tare_offset;
    out.force_time.time[i] = out.mass_time.time[i] = time;
    out.force_time.value[i] = value;
    out.mass_time.value[i] = value / gravity;
  }
}

// Final reading: median of the settle window; flags a reading still changing.
void measureFinalMass(const DischargeSettings& settings, DischargeResult& out) {
  const std::vector<double>& time = out.mass_time.time;
  const std::vector<double>& mass = out.mass_time.value;
  const size_t n = mass.size();
  const size_t after = n - out.arrival.index;
  size_t start = n - std::max<size_t>(std::min<size_t>(after, 10), after / 10);
  if (settings.settle_window > 0)
    start = indexAtOrAfter(time, time.back() - settings.settle_window);
  // At least 3 samples, none before the arrival.
  const size_t last_start = std::max(out.arrival.index, n >= 3 ? n - 3 : size_t{0});
  start = std::min(std::max(start, out.arrival.index), last_start);
  const std::vector<double> tail(mass.begin() + start, mass.end());
  out.discharged_mass = median(tail);
  out.discharged_mass_stderr = robustSigma(tail) / std::sqrt(static_cast<double>(tail.size()));
  out.settle_window_start = time[start];
  out.settle_window_end = time.back();
  if (tail.size() >= 3) {
    const LineFit trend = fitLine(time, mass, start, n);
    const double change = std::abs(trend.slope) * (time.back() - time[start]);
    const double tolerance =
        0.01 * std::abs(out.discharged_mass) + 3 * out.arrival.noise_sigma / settings.gravity;
    if (change > tolerance)
      out.warnings.push_back(
          "the reading has not settled by the end of the recording: it changes by " +
          fmt(change, "kg") + " over the settle window");
  }
  out.mass_valid = out.discharged_mass > 0;
  if (!out.mass_valid)
    out.warnings.push_back("the settled reading is not positive: no discharge measured");
}

// Discharge time between 5 % and 95 % of the final mass, on the median-filtered mass.
void measureDischargeTime(const std::vector<double>& smooth, DischargeResult& out) {
  const auto& time = out.mass_time.time;
  const auto t5 = firstCrossing(smooth, time, out.arrival.index, 0.05 * out.discharged_mass);
  const auto t95 = firstCrossing(smooth, time, out.arrival.index, 0.95 * out.discharged_mass);
  out.discharge_time_valid = t5 && t95 && *t95 > *t5;
  if (!out.discharge_time_valid) {
    out.warnings.push_back("the mass never crosses 5 % and 95 % of the final reading in order");
    return;
  }
  out.time_5 = *t5;
  out.time_95 = *t95;
  out.discharge_time = *t95 - *t5;
}

// Mass flow rate: least-squares slope of the mass between the fit window's fractions.
void measureFlowRate(const std::vector<double>& smooth, const DischargeSettings& settings,
                     DischargeResult& out) {
  const auto& time = out.mass_time.time;
  const size_t n = time.size();
  const double m = out.discharged_mass;
  const auto start = firstCrossing(smooth, time, out.arrival.index, settings.flow_fit_low * m);
  const auto end = firstCrossing(smooth, time, out.arrival.index, settings.flow_fit_high * m);
  const size_t a = start ? indexAtOrAfter(time, *start) : n;
  const size_t b = end ? indexAtOrAfter(time, *end) : n;
  if (a + 3 <= b && b <= n) {
    const LineFit fit = fitLine(time, out.mass_time.value, a, b);
    out.flow_valid = fit.slope > 0;
    out.mass_flow_rate = fit.slope;
    out.mass_flow_rate_stderr = fit.slope_stderr;
    out.flow_fit_start = time[a];
    out.flow_fit_end = time[b - 1];
  }
  if (!out.flow_valid)
    out.warnings.push_back("no steady part to fit the mass flow rate on (between " +
                           fmt(100 * settings.flow_fit_low, "%") + " and " +
                           fmt(100 * settings.flow_fit_high, "%") + " of the discharged mass)");
}

}  // namespace

DischargeResult analyseDischarge(const TimeSeries& force, const DischargeSettings& settings) {
  DischargeResult out;
  const TimeSeries f = uniformSignal(force, settings, out);
  const size_t n = f.size();

  // Baseline before the gate (or the start of the record), then the arrival.
  const size_t gate_index = gateIndex(f, settings);
  const size_t baseline_end = settings.gate_open_time
                                  ? std::max(gate_index, kMinBaseline)
                                  : std::min(std::max(kMinBaseline, n / 50), n / 4);
  if (settings.gate_open_time && gate_index < kMinBaseline)
    out.warnings.push_back(
        "fewer than 16 samples before the gate opens: the baseline uses the first 16 samples");
  out.arrival = detectOnset(f.value, f.time.front(), out.sample_interval, baseline_end,
                            baseline_end, settings.onset);
  if (!out.arrival.found)
    out.warnings.push_back("no arrival found: the platform force never rises " +
                           fmt(settings.onset.threshold_sigma, "sigma") +
                           " above the baseline for " + std::to_string(settings.onset.persistence) +
                           " samples");

  placeGate(f, settings, out);
  tare(f, settings.gate_open_time ? gate_index : baseline_end, settings, out);
  buildSeries(f, settings.gravity, out);
  if (!out.arrival.found) return out;

  out.arrival_valid = out.gate_open_source == "manifest";
  out.arrival_time = out.arrival.time - out.gate_open_time;
  out.arrival_uncertainty = out.arrival.uncertainty;
  if (out.arrival_valid && out.arrival_time < 0)
    out.warnings.push_back("the force rises before the stated gate opening");

  measureFinalMass(settings, out);
  if (!out.mass_valid) return out;
  const std::vector<double> smooth =
      runningMedian(out.mass_time.value, settings.onset.median_window);
  measureDischargeTime(smooth, out);
  measureFlowRate(smooth, settings, out);
  return out;
}

}  // namespace graintwin::signals
