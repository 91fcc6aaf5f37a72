// A slump run's observables under the keys of shared/reference/observables.md (units in the
// key names: mm, deg, kg/m^3), for summary.json, and in result.h5's /observables in the layout
// of docs/record-schema.md (scalars with `unit`; profiles as groups kind = "profile" with x, h).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/rigs/slump_run.h"

namespace graintwin::sim::rigs {

// The observables (and the rig run's facts: fill height and mass, release time, rest flags).
nlohmann::json slumpObservablesJson(const SlumpOutcome& outcome, const SlumpScene& scene);

// Adds /observables (scalars and the two profiles) to an HDF5 file that exists and is closed.
void writeSlumpObservablesH5(const std::string& path, const SlumpOutcome& outcome);

// One line per observable for the terminal ("angle_of_repose_deg = 37.2 +- 0.4").
std::string slumpReportText(const SlumpOutcome& outcome);

}  // namespace graintwin::sim::rigs
