#include "graintwin/compare/family_verdict.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "graintwin/core/student_t.h"
#include "graintwin/core/error.h"

namespace graintwin::compare {

FamilyVerdict familyVerdict(const std::vector<Metric>& metrics, double level) {
  if (!(level > 0 && level < 1))
    throw Error("family-wise verdict: the level must lie in (0, 1)", GT_CODE_LOCATION);
  FamilyVerdict f;
  f.level = level;
  for (const Metric& m : metrics) f.judged += m.verdict != Verdict::not_judged;
  if (f.judged == 0) return f;
  f.per_metric_level = std::pow(level, 1.0 / static_cast<double>(f.judged));
  const double quantile = 0.5 * (1 + f.per_metric_level);
  for (const Metric& m : metrics) {
    if (m.verdict == Verdict::not_judged || !m.tolerance) continue;
    FamilyBound b;
    b.key = m.key;
    b.threshold = *m.tolerance;
    if (m.replicates) {
      const ReplicateSpread& s = m.replicates->spread;
      b.coverage_factor = stats::studentTQuantile(quantile, s.degrees_of_freedom);
      b.threshold = std::max(b.threshold, b.coverage_factor * s.combined_uncertainty);
    }
    b.within = std::abs(m.value) <= b.threshold;
    if (!b.within) f.outside.push_back(m.key);
    if (b.within && m.verdict == Verdict::fail) f.within_family_only.push_back(m.key);
    f.bounds.push_back(b);
  }
  f.passed = f.outside.empty();
  return f;
}

}  // namespace graintwin::compare
