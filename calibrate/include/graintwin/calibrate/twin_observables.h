// The observables a calibration fits, read from a twin run's metrics.json (docs/compare.md):
// each metric with both sides (flank angles, pile height, bulk density, discharge time, mass
// flow rate, arrival...) gives the simulated and the recorded quantity in the quantity's unit,
// with the measurement uncertainty converted to that unit. Metrics that are themselves a
// distance between the two sides (profile RMSE and maximum deviation, force-time NRMSE) are
// left out: their value at the true parameters is not zero but the pile's own seed-to-seed
// difference, and the signed maximum jumps between the flanks; the two-sided quantities carry
// the same information smoothly. Discrete verdicts (column stands or not) are kept as 0/1 with
// half a unit of doubt.
#pragma once

#include <string>

#include "graintwin/calibrate/campaign_store.h"

namespace graintwin::calibrate {

// Reads `metrics_json` of the twin of `recording`. Throws InputError naming the file for a file
// that is not a twin's metrics.json.
RecordingResult readTwinObservables(const std::string& metrics_json, const std::string& recording);

}  // namespace graintwin::calibrate
