// The hopper-discharge observables of a platform force signal (keys of observables.md):
// force_time, arrival_time_s, discharged_mass_kg, discharge_time_s, mass_flow_rate_kg_s, plus
// the discharged mass against time. Physics of the signal (rigs.md): nothing until the free
// fall time t_f after the gate opens, a step of W g t_f (impact), a slope W g, then the
// discharged weight. So F/g is the mass that has left the hopper, W t, during steady flow.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graintwin/core/onset_detection.h"
#include "graintwin/core/time_series.h"

namespace graintwin::signals {

struct DischargeSettings {
  double gravity = 9.80665;              // m/s^2, local gravity: mass = force / gravity
  double sample_interval = 0;            // s, uniform time base; 0 = the median logger interval
  std::optional<double> gate_open_time;  // s on the logger's clock, when the operator knows it
  double drop_height = 0;                // m, outlet to platform; 0 = unknown. Used only to
                                         // estimate the gate opening when it is not given.
  OnsetSettings onset;                   // arrival detection
  double flow_fit_low = 0.2;             // -, fraction of the discharged mass starting the fit
  double flow_fit_high = 0.8;            // -, fraction ending the fit window
  double settle_window = 0;              // s, tail averaged for the final reading; 0 = last 10 %
                                         // of the samples after the arrival
};

struct DischargeResult {
  TimeSeries force_time;         // s from the gate opening, N tared; uniform time base
  TimeSeries mass_time;          // s from the gate opening, kg: tared force / gravity
  double sample_interval = 0;    // s, of force_time
  double gate_open_time = 0;     // s on the logger's clock
  std::string gate_open_source;  // "manifest", "estimated: arrival minus free-fall time", or
                                 // "unknown: first sample"
  double tare_offset = 0;        // N, subtracted from the signal: median of the tare window
  double tare_window_start = 0, tare_window_end = 0;  // s on the logger's clock
  size_t tare_samples = 0;                            // samples in the tare window
  Onset arrival;                      // detection details, times on the logger's clock
  bool arrival_valid = false;         // arrival found and the gate opening known (not estimated)
  double arrival_time = 0;            // s after the gate opening
  double arrival_uncertainty = 0;     // s, one standard uncertainty
  bool mass_valid = false;            // a positive settled reading was found
  double discharged_mass = 0;         // kg, final platform force / gravity
  double discharged_mass_stderr = 0;  // kg, standard error of the tail mean
  double settle_window_start = 0, settle_window_end = 0;  // s after the gate opening
  bool discharge_time_valid = false;
  double discharge_time = 0;       // s, between 5 % and 95 % of the discharged mass
  double time_5 = 0, time_95 = 0;  // s after the gate opening
  bool flow_valid = false;
  double mass_flow_rate = 0;                    // kg/s, slope of the mass over the fit window
  double mass_flow_rate_stderr = 0;             // kg/s
  double flow_fit_start = 0, flow_fit_end = 0;  // s after the gate opening
  std::vector<std::string> warnings;            // what could not be measured or looks doubtful
};

// `force`: total platform force (N) against the logger's clock (s), strictly increasing.
// Throws InputError when the signal is too short to analyse.
DischargeResult analyseDischarge(const TimeSeries& force, const DischargeSettings& settings);

}  // namespace graintwin::signals
