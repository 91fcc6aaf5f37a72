// Private: the steps every twin (slump, hopper, drum) shares: the rig and its overrides, the
// compare settings, the outputs, the replicates' provenance and warnings.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "graintwin/compare/comparison.h"
#include "graintwin/twin/experiment_source.h"
#include "graintwin/twin/rig_selection.h"
#include "graintwin/twin/twin_run.h"

namespace graintwin::twin::detail {

double secondsSince(std::chrono::steady_clock::time_point t0);

// The rig description for the recording and the overrides: the manifest's, then the user's.
std::vector<std::string> rigOverrides(const TwinOptions& o, const ExperimentSource& e,
                                      RigSelection& rig);

compare::CompareSettings compareSettings(const TwinOptions& o, const ExperimentSource& e);

// OUTPUT/metrics.json and OUTPUT/report.html of result.comparison (paths into `result`).
void writeOutputs(const std::string& output, TwinResult& result);

// Replicates, their seeds and how many run at once, in the simulation's provenance.
void addReplicateProvenance(compare::Provenance& p, const std::vector<std::uint64_t>& seeds,
                            size_t jobs);

// Each replicate's warnings, named by its seed when there are several.
void addReplicateWarnings(std::vector<std::string>& out, const std::vector<std::string>& warnings,
                          std::uint64_t seed, size_t replicates);

// The warnings known before the simulation, the recording's then the inputs' plausibility:
// told to `warn` now, returned for metrics.json.
std::vector<std::string> warningsBeforeRun(const ExperimentSource& e,
                                           const std::vector<std::string>& plausibility,
                                           const WarningSink& warn);

}  // namespace graintwin::twin::detail
