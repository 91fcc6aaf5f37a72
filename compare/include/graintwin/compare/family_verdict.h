// The recording's verdict over all its metrics at once (docs/compare.md, "The family-wise
// verdict"). Each metric passes at 95 % on its own (|d| <= max(tolerance, k u_c)); with M
// judged metrics a parameter-correct simulation would still fail one of them with probability
// up to 1 - 0.95^M (26 % for six). The family-wise verdict keeps that probability at 5 %: each
// metric is judged at the Sidak level 0.95^(1/M), that is with the coverage factor
//     k_fw = t_q(nu), q = (1 + 0.95^(1/M)) / 2
// (nu the metric's Welch-Satterthwaite degrees of freedom). Sidak's level is exact for
// independent metrics and conservative for positively correlated ones (the two flanks, the
// profile RMSE and the height move together), so the family-wise level is at least 95 %.
// Without replicates (no u_c to widen) a metric's bound is its tolerance, as before.
//
//   FamilyVerdict f = familyVerdict(comparison.metrics);
//   f.passed;  // every judged metric within its family-wise bound
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "graintwin/compare/metrics.h"

namespace graintwin::compare {

struct FamilyBound {
  std::string key;             // the metric's key
  double coverage_factor = 0;  // k_fw (-); 0 for a metric without replicates
  double threshold = 0;        // max(tolerance, k_fw u_c) (the metric's unit)
  bool within = false;         // |d| <= threshold
};

struct FamilyVerdict {
  double level = 0.95;              // the family's confidence level (-)
  size_t judged = 0;                // M, metrics with a verdict
  double per_metric_level = 0;      // level^(1/M) (-)
  std::vector<FamilyBound> bounds;  // one per judged metric, in the metrics' order
  bool passed = true;               // every bound holds
  // Keys outside their family-wise bound; and those that fail at 95 % on their own but are
  // within it (a difference one of M metrics shows by chance that often).
  std::vector<std::string> outside, within_family_only;
};

// The family-wise verdict over the judged metrics of `metrics` at `level` (0 < level < 1).
FamilyVerdict familyVerdict(const std::vector<Metric>& metrics, double level = 0.95);

}  // namespace graintwin::compare
