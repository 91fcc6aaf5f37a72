// One experiment against N simulations that differ only in the seed (docs/compare.md,
// "Replicates"): the difference is taken against the replicates' mean, and each metric carries
// the simulation's spread beside the measurement uncertainty (replicate_spread.h).
//
//   compare::Comparison c = compare::compareReplicates(exp, {sim_seed1, sim_seed2, sim_seed3});
//   c.metrics[0].replicates->spread.spread;  // the simulation's scatter of that metric
//
// The mean side: every scalar the mean of the replicates that have it (its uncertainty the mean
// of theirs), the pile profile the mean of the centred profiles, the force the mean signal
// (replicate_band.h); labels, provenance and images are the first replicate's. Scalar metrics
// (flank angles, height, density, flow rate ...) are linear in the simulated value: their value
// is the mean of the per-replicate values and s their sample standard deviation. The profile
// RMSE and maximum deviation are taken against the mean profile, with s the RMS of the band's
// pointwise standard deviation over the common support (RMSE) or its largest value there
// (maximum deviation); the force NRMSE against the mean force, s the band's RMS
// standard deviation over the aligned window divided by the experiment's range.
#pragma once

#include <optional>
#include <vector>

#include "graintwin/compare/comparison.h"

namespace graintwin::compare {

// One replicate: compareObservables(experiment, replicates[0]) exactly. Throws graintwin::Error
// on an empty `replicates`.
Comparison compareReplicates(const Observables& experiment,
                             const std::vector<Observables>& replicates,
                             const CompareSettings& settings = {});

// The mean side of `replicates` as described above; the bands it was made from (when the
// replicates carry those curves) go to `c`.
Observables meanObservables(const std::vector<Observables>& replicates, Comparison& c);

}  // namespace graintwin::compare
