// The band of N simulated curves of the same inputs but the seed: their mean, sample standard
// deviation, minimum and maximum on one grid (the report draws min-max around the mean; the
// profile and force metrics take their spread from it, docs/compare.md "Replicates").
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "graintwin/core/pile_profile.h"
#include "graintwin/core/time_series.h"

namespace graintwin::compare {

struct ReplicateBand {
  std::vector<double> x;       // grid: m for a profile (about the mean profile's pile axis),
                               //   s for a force (each replicate's own gate opening at 0)
  std::vector<double> mean;    // at x: m (height) or N (force)
  std::vector<double> spread;  // at x, sample standard deviation over the replicates (N - 1)
  std::vector<double> low;     // at x, the smallest replicate value
  std::vector<double> high;    // at x, the largest replicate value
  size_t replicates = 0;       // N

  // The band's standard deviation at `at` by linear interpolation; nullopt outside the grid.
  std::optional<double> spreadAt(double at) const;
};

// Pile profiles (each in its own frame, at least one, each x strictly increasing): each
// centred on its silhouette axis and read on the first's grid where every profile covers it.
// `mean_profile` receives the mean profile (the grid, not re-centred); the band's x is about
// the mean profile's own silhouette axis (the frame compare's alignment centres it in).
ReplicateBand profileBand(const std::vector<PileProfile>& profiles, PileProfile& mean_profile);

// Signals on their own clocks (at least one, times strictly increasing), read on the first's
// times; a signal shorter than the first holds its end value (a platform at rest).
ReplicateBand curveBand(const std::vector<TimeSeries>& series);

}  // namespace graintwin::compare
