// Aligning a simulated platform force signal with the measured one (docs/compare.md).
//
// Both signals have t = 0 at their own gate opening, but a lab clock's gate opening is often
// only estimated, so the shift between the two is measured, two ways, both reported:
//  (a) onset: the arrival (first departure from the noise band, core's detectOnset) on each
//      side; shift = t_arrival(experiment) - t_arrival(simulation). Uncertainty: the two onset
//      uncertainties in quadrature.
//  (b) cross-correlation of dF/dt (central differences of the signals after a running median,
//      which takes impact spikes out and keeps steps, and a moving-average smoothing, on a
//      common time base; its rising part max(dF/dt, 0) only, so that the end of
//      the flow, a downward step whose time depends on the mass and rate that differ between
//      the sides, does not compete with the arrival): the lag maximising the normalised
//      correlation, refined to a fraction of a sample by a parabola through the peak and its
//      neighbours. Uncertainty: Gauss-Newton, sqrt(mean r^2 / sum (dF_sim/dt)^2) with r the force
//      residual after alignment (model misfit and noise both count), at least dt / sqrt(6) (a
//      sampled step is placed only within a sample on each side).
// The better-conditioned estimate is used: the one with the smaller standard uncertainty,
// among the valid ones; cross-correlation is invalid when its peak is not distinct
// (peak-to-sidelobe ratio below `min_peak_to_sidelobe`) and onset when either side's onset
// signal-to-noise ratio (step height / noise sigma) is below `min_onset_snr`.
// Independent anchors (rigs.md: nothing until t_f = sqrt(2h/g), a step W g t_f, a slope W g,
// settling at the discharged weight) are measured on each side and reported: the arrival time,
// the step height, the steady slope, and where the steady line crosses F = 0, which is the
// gate opening (F = W g (t - t_arr) + W g t_f vanishes at t_arr - t_f). The anchor shift
// (difference of those crossings) is a third estimate, reported as a check, not used.
#pragma once

#include <string>
#include <vector>

#include "graintwin/compare/resample.h"
#include "graintwin/core/onset_detection.h"
#include "graintwin/core/time_series.h"

namespace graintwin::compare {

struct ForceAlignmentSettings {
  double gravity = 9.80665;           // m/s^2
  double sample_interval = 0;         // s, common time base; 0 = the coarser median interval
  double max_shift = 0;               // s, cross-correlation search range +- about the valid
                                      // onset shift (else 0); 0 = a quarter of the shorter
                                      // signal's duration
  double smoothing = 0;               // s, moving-average width before differentiating;
                                      // 0 = 5 samples of the common base
  double min_peak_to_sidelobe = 1.5;  // -, below it the correlation peak is ambiguous
  double min_onset_snr = 5.0;         // -, step height / noise sigma needed for onset
  double steady_low = 0.2;            // -, steady window: from this fraction of the final force
  double steady_high = 0.8;           // -, to this fraction of the final force
  signals::OnsetSettings onset;       // arrival detection (core)
};

// One estimate of the shift to add to simulation times to put them on the experiment's clock.
struct ShiftEstimate {
  std::string method;           // "onset", "cross-correlation" or "anchor: steady-line crossing"
  bool valid = false;           // false: not measurable or ill-conditioned (see `note`)
  double shift = 0;             // s, t_experiment = t_simulation + shift
  double uncertainty = 0;       // s, one standard uncertainty
  double conditioning = 0;      // -, onset: min of the two SNRs; cross-correlation: peak-to-
                                // sidelobe ratio of the dF/dt correlation; anchor: 0
  double peak_correlation = 0;  // -, cross-correlation only: normalised correlation at the peak
  std::string note;             // why invalid, or what limited it
};

// The platform-physics anchors of one signal (own clock).
struct PlatformAnchors {
  bool arrival_found = false;
  double arrival_time = 0;         // s, onset of the force (core detectOnset)
  double arrival_uncertainty = 0;  // s
  double noise_sigma = 0;          // N, robust sigma of the baseline
  double baseline_level = 0;       // N, the baseline line at the arrival
  double onset_snr = 0;            // -, step height / noise sigma (0 without a step)
  bool steady_found = false;
  double steady_slope = 0;                  // N/s, line fit over the steady window: W g
  double steady_slope_stderr = 0;           // N/s
  double steady_start = 0, steady_end = 0;  // s, the window used
  double step_height = 0;                   // N, steady line at the arrival minus the baseline:
                                            // W g t_f (impact momentum flux)
  double zero_crossing_time = 0;            // s, steady line's F = 0: the implied gate opening
  double implied_fall_time = 0;             // s, step_height / steady_slope = t_f
  double final_force = 0;                   // N, median of the last 10 % of the samples
};

struct ForceAlignment {
  ShiftEstimate onset;              // (a)
  ShiftEstimate cross_correlation;  // (b)
  ShiftEstimate anchor;             // steady-line crossings, a check
  std::string chosen;               // method of the estimate used ("" when none valid)
  double shift = 0;                 // s, used: t_experiment = t_simulation + shift
  double shift_uncertainty = 0;     // s
  PlatformAnchors experiment, simulation;
  TimeBase base;                  // the common time base (experiment's clock) of the window
  TimeSeries experiment_aligned;  // experiment force on `base`, N
  TimeSeries simulation_aligned;  // simulation force shifted by `shift`, on `base`, N
  std::vector<std::string> warnings;
  bool valid() const { return !chosen.empty(); }
};

// Anchors of one platform force signal (t = 0 at the own gate opening, N).
PlatformAnchors measureAnchors(const TimeSeries& force, const ForceAlignmentSettings& settings);

// Both estimates, the choice and the two signals on the aligned window. Throws InputError when
// a signal has fewer than 20 samples or non-increasing times.
ForceAlignment alignForceTime(const TimeSeries& experiment, const TimeSeries& simulation,
                              const ForceAlignmentSettings& settings = {});

}  // namespace graintwin::compare
