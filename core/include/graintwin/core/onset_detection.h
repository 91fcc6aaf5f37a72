// The first time a signal leaves its baseline: robust to noise (threshold on a robust sigma),
// drift (a fitted baseline line), and spikes (running median plus a persistence rule); refined
// by a two-phase regression (flat baseline, then a straight line) with an uncertainty from the
// regression's error profile.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace graintwin::signals {

struct OnsetSettings {
  int median_window = 5;         // samples, odd: running median that removes spikes
  double threshold_sigma = 5.0;  // -, detection threshold in robust noise sigmas
  int persistence = 5;           // samples the filtered signal must stay above the threshold
  int refine_after = 40;         // samples after the detection used by the two-phase fit
};

struct Onset {
  bool found = false;
  size_t index = 0;             // first sample at or after the onset
  double time = 0;              // s, on the signal's time axis: midway between index-1 and index
  double uncertainty = 0;       // s, one standard uncertainty of `time`
  double noise_sigma = 0;       // signal unit, robust sigma of the raw baseline residuals
  double threshold = 0;         // signal unit, above the baseline line
  double baseline_level = 0;    // signal unit, baseline line at the onset
  double baseline_drift = 0;    // signal unit per s, slope of the baseline line
  size_t baseline_samples = 0;  // samples used for the baseline
};

// `values` sampled uniformly from `t0` with interval `dt`. The baseline is samples
// [0, baseline_end); the onset is searched for from `search_from` (>= baseline_end) on.
// Rising onsets only (the platform force grows).
Onset detectOnset(std::span<const double> values, double t0, double dt, size_t baseline_end,
                  size_t search_from, const OnsetSettings& settings = {});

}  // namespace graintwin::signals
