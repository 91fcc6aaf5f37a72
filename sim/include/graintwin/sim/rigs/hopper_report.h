// A hopper run's observables under the keys of shared/reference/observables.md ("Hopper
// discharge"; units in the key names), for summary.json, and in result.h5's /observables in the
// layout of docs/record-schema.md (scalars with `unit`; force_time as a group kind =
// "time_series" with t, value; profiles as groups kind = "profile" with x, h; pile_below as a
// group of the pile observables).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "graintwin/sim/rigs/hopper_run.h"

namespace graintwin::sim::rigs {

// The observables and the run's facts: fill, gate timing, mass accounting, rest flags.
nlohmann::json hopperObservablesJson(const HopperOutcome& outcome, const HopperScene& scene);

// Adds /observables to an HDF5 file that exists and is closed.
void writeHopperObservablesH5(const std::string& path, const HopperOutcome& outcome);

// One line per observable for the terminal.
std::string hopperReportText(const HopperOutcome& outcome);

}  // namespace graintwin::sim::rigs
