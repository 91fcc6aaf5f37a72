// The run-to-run scatter of one observable from replicates: runs at the same parameters that
// differ only in their seed (the twin's replicates near the best point). The pooled standard
// deviation  s^2 = sum_g sum_k (y_gk - mean_g)^2 / sum_g (n_g - 1)  uses every group of two or
// more runs, so replicates at several points add up. It is Target::scatterSd.
#pragma once

#include <vector>

namespace graintwin::calibrate {

struct ScatterEstimate {
  double sd = 0.0;           // the observable's unit; 0 when there are no degrees of freedom
  int degreesOfFreedom = 0;  // sum_g (n_g - 1)
};

// `groups`: the observable's values, one vector per replicated parameter set.
ScatterEstimate pooledScatter(const std::vector<std::vector<double>>& groups);

}  // namespace graintwin::calibrate
