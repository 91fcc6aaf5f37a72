#include "graintwin/diagnose/judgement.h"

#include <algorithm>
#include <cmath>

namespace graintwin::diagnose {

double separationThreshold(int residuals) {
  return std::max(2.0, std::sqrt(2.0 * std::max(residuals, 0)));
}

Judgement judgeCandidates(const std::vector<double>& criteria, double gap_before, int residuals) {
  Judgement j;
  j.threshold = separationThreshold(residuals);
  int best = -1;
  for (size_t k = 0; k < criteria.size(); ++k)
    if (std::isfinite(criteria[k]) &&
        (best < 0 || criteria[k] < criteria[static_cast<size_t>(best)]))
      best = static_cast<int>(k);
  if (best < 0 || gap_before - criteria[static_cast<size_t>(best)] <= j.threshold) return j;
  j.winner = best;
  for (size_t k = 0; k < criteria.size(); ++k)
    if (static_cast<int>(k) != best && std::isfinite(criteria[k]) &&
        criteria[k] - criteria[static_cast<size_t>(best)] < j.threshold)
      j.not_separable.push_back(static_cast<int>(k));
  return j;
}

}  // namespace graintwin::diagnose
