// The compared curves of a twin run (metrics.json `curves`, docs/compare.md): each side's pile
// profile centred on its axis and the platform force on the aligned window, for the calibration
// report's before/after overlays (the recording, the start material, the calibrated one).
#pragma once

#include <optional>
#include <string>

#include "graintwin/core/pile_profile.h"
#include "graintwin/core/time_series.h"

namespace graintwin::calibrate {

struct TwinCurves {
  std::optional<PileProfile> experiment_profile, simulation_profile;  // m, about the axis
  std::optional<TimeSeries> experiment_force, simulation_force;       // s, N (aligned window)
};

// Reads the curves of `metrics_json`; absent curves stay empty (an older twin's file has none).
// Throws InputError naming the file when it cannot be read or a curve is malformed.
TwinCurves readTwinCurves(const std::string& metrics_json);

}  // namespace graintwin::calibrate
