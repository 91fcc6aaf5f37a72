// A rig run's observables in one form for the three outputs: summary.json (the observables.md
// keys at the top level), result.h5's /observables (scalars with `unit`, series as groups
// kind = "time_series", profiles as groups kind = "profile" with x, h in mm, the layout of
// docs/record-schema.md) and the terminal summary. Values are in the units of their keys.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "graintwin/core/pile_profile.h"
#include "graintwin/core/time_series.h"

namespace graintwin::sim::rigs {

struct RigScalar {
  std::string key;    // observables.md key (unit in the name)
  double value = 0;   // in the key's unit
  std::string unit;   // "-", "deg", "mm", "kg", ...
  bool shown = true;  // printed in the terminal summary
};

struct RigObservables {
  std::vector<RigScalar> scalars;
  std::vector<TimeSeries> series;  // SI (s against `unit`), result.h5 only
  std::vector<std::pair<std::string, PileProfile>> profiles;  // m; json {x_mm, h_mm}, h5 in mm
  nlohmann::json extra = nlohmann::json::object();  // summary.json only (facts of the run)
  std::vector<std::string> warnings;
};

nlohmann::json observablesJson(const RigObservables& o);

// Adds /observables to an HDF5 file that exists and is closed.
void writeObservablesH5(const std::string& path, const RigObservables& o);

// One line per shown scalar ("  restitution = 0.55"), then the warnings.
std::string observablesText(const RigObservables& o);

}  // namespace graintwin::sim::rigs
