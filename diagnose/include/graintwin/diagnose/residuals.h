// The normalised residuals of a twin against its recordings (docs/diagnose.md): for each
// observable a calibration fitted (the campaign's targets), z = (simulated - recorded) / sigma
// with sigma^2 the recording's measurement variance plus the simulation's run-to-run variance
// (the campaign's replicates). A twin at the right physics has z ~ N(0, 1); the gap is the
// total squared normalised residual, sum z^2.
#pragma once

#include <string>
#include <vector>

#include "graintwin/calibrate/campaign_store.h"
#include "graintwin/calibrate/objective.h"

namespace graintwin::diagnose {

struct Residual {
  std::string recording;   // the recording's short name (calibrate::recordingNames)
  std::string observable;  // the metrics.json key, e.g. "angle_left_difference_deg"
  std::string unit;        // of simulation and experiment: "deg", "mm", "kg/m^3", "s", "kg/s", "-"
  double simulation = 0;   // the twin's quantity, in `unit`
  double experiment = 0;   // the recording's, in `unit`
  double sigma = 0;        // sqrt(measurement^2 + run-to-run scatter^2), in `unit`, > 0
  double z = 0;            // (simulation - experiment) / sigma, -
};

// One residual per target (name "<recording>.<key>") whose observable the twin of that
// recording gave; `names` are the recordings' short names in the order of `twins`. The
// measurement uncertainty is the twin's own (both sides' vision), the scatter the target's.
std::vector<Residual> normalisedResiduals(const std::vector<calibrate::Target>& targets,
                                          const std::vector<std::string>& names,
                                          const std::vector<calibrate::RecordingResult>& twins);

// sum z^2 over `residuals` (-): the gap the report shows shrinking.
double gap(const std::vector<Residual>& residuals);

// The residuals of `after` restricted to the targets present in `before` too, and the reverse:
// both gaps over the same observables (an observable one twin lacks is left out of both).
void commonResiduals(std::vector<Residual>& before, std::vector<Residual>& after);

}  // namespace graintwin::diagnose
