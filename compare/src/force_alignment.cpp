#include "graintwin/compare/force_alignment.h"

#include <cmath>
#include <cstdio>

#include "cross_correlation.h"
#include "force_signal.h"
#include "graintwin/core/signal_filters.h"

namespace graintwin::compare {
namespace {

std::string fmt(const char* format, double v) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

ShiftEstimate onsetShift(const PlatformAnchors& e, const PlatformAnchors& s,
                         const ForceAlignmentSettings& settings) {
  ShiftEstimate est;
  est.method = "onset";
  if (!e.arrival_found || !s.arrival_found) {
    est.note = std::string("no arrival found on the ") +
               (e.arrival_found ? "simulation" : "experiment") + " signal";
    return est;
  }
  est.shift = e.arrival_time - s.arrival_time;
  est.uncertainty = std::hypot(e.arrival_uncertainty, s.arrival_uncertainty);
  est.conditioning = std::min(e.onset_snr, s.onset_snr);
  est.valid = est.conditioning >= settings.min_onset_snr;
  if (!est.valid)
    est.note = fmt("onset signal-to-noise ratio %.3g below the minimum", est.conditioning);
  return est;
}

// First-order uncertainty of where a steady line crosses the baseline: the slope's error acts
// over the distance from the fit window's centre to the crossing.
double crossingUncertainty(const PlatformAnchors& a) {
  const double centre = 0.5 * (a.steady_start + a.steady_end);
  return std::abs(centre - a.zero_crossing_time) * a.steady_slope_stderr / a.steady_slope;
}

ShiftEstimate anchorShift(const PlatformAnchors& e, const PlatformAnchors& s) {
  ShiftEstimate est;
  est.method = "anchor: steady-line crossing";
  est.valid = e.steady_found && s.steady_found;
  if (!est.valid) {
    est.note = "no steady part on one side";
    return est;
  }
  est.shift = e.zero_crossing_time - s.zero_crossing_time;
  est.uncertainty = std::hypot(crossingUncertainty(e), crossingUncertainty(s));
  return est;
}

// The valid estimate with the smaller uncertainty.
const ShiftEstimate* choose(const ShiftEstimate& a, const ShiftEstimate& b) {
  if (a.valid && b.valid) return a.uncertainty <= b.uncertainty ? &a : &b;
  if (a.valid) return &a;
  if (b.valid) return &b;
  return nullptr;
}

void alignedWindow(const TimeSeries& e, const TimeSeries& s, double dt, ForceAlignment& out) {
  const TimeSeries shifted = shiftedInTime(averagedOver(s, dt), out.shift);
  out.base = commonTimeBase(e, shifted, dt);
  if (out.base.count < 2) {
    out.warnings.push_back("the aligned signals do not overlap");
    return;
  }
  out.experiment_aligned = resampleOnto(averagedOver(e, dt), out.base);
  out.simulation_aligned = resampleOnto(shifted, out.base);
}

void checkAnchors(ForceAlignment& out) {
  if (!out.anchor.valid || !out.valid()) return;
  const double diff = out.anchor.shift - out.shift;
  const double u = std::hypot(out.anchor.uncertainty, out.shift_uncertainty);
  if (std::abs(diff) > 3 * u)
    out.warnings.push_back(
        fmt("the steady-line anchors disagree with the chosen shift by %.4g s", diff) +
        fmt(" (%.2g combined standard uncertainties): the signals' shapes "
            "differ (step height or flow rate)",
            std::abs(diff) / u));
}

}  // namespace

ForceAlignment alignForceTime(const TimeSeries& experiment, const TimeSeries& simulation,
                              const ForceAlignmentSettings& settings) {
  detail::checkForceSignal(experiment, "experiment");
  detail::checkForceSignal(simulation, "simulation");
  const double dt = settings.sample_interval > 0
                        ? settings.sample_interval
                        : std::max(signals::medianInterval(experiment.time),
                                   signals::medianInterval(simulation.time));
  ForceAlignmentSettings common = settings;
  common.sample_interval = dt;
  ForceAlignment out;
  out.experiment = measureAnchors(experiment, common);
  out.simulation = measureAnchors(simulation, common);
  out.onset = onsetShift(out.experiment, out.simulation, settings);
  const TimeSeries e = detail::uniformForce(experiment, dt);
  const TimeSeries s = detail::uniformForce(simulation, dt);
  // The search range is centred on a valid onset shift: a lab clock whose zero is only the
  // first sample can be seconds off, more than the range.
  out.cross_correlation =
      detail::crossCorrelationShift(e, s, dt, settings, out.onset.valid ? out.onset.shift : 0.0);
  out.anchor = anchorShift(out.experiment, out.simulation);
  if (const ShiftEstimate* best = choose(out.onset, out.cross_correlation)) {
    out.chosen = best->method;
    out.shift = best->shift;
    out.shift_uncertainty = best->uncertainty;
  } else {
    out.warnings.push_back("neither onset (" + out.onset.note + ") nor cross-correlation (" +
                           out.cross_correlation.note + ") gives a shift: signals not shifted");
  }
  alignedWindow(experiment, simulation, dt, out);
  checkAnchors(out);
  return out;
}

}  // namespace graintwin::compare
