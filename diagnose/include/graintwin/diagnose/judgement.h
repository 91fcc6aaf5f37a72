// Step 5 of a diagnosis (docs/diagnose.md): from the candidates' criteria (AIC: their twin's
// gap + 2 x their added parameters), the winner and the candidates it cannot be told from. The
// winner has the smallest criterion and must beat the model without any effect (its gap) by
// more than the threshold; others within the threshold of it are not separable.
#pragma once

#include <vector>

namespace graintwin::diagnose {

// The criterion difference under which two candidates count as equally good: 2 (Burnham and
// Anderson's "substantial support"), or the chi-square's own seed-to-seed spread sqrt(2 n)
// for n residuals when that is larger (one twin per candidate).
double separationThreshold(int residuals);

struct Judgement {
  int winner = -1;                 // index into the criteria; -1: none beats the model
  std::vector<int> not_separable;  // others within `threshold` of the winner
  double threshold = 2;            // separationThreshold(residuals)
};

// `criteria`: per candidate, NaN for one not calibrated or not comparable (its twin lacks an
// observable); `gap_before`: the model's own gap over the same `residuals` observables.
Judgement judgeCandidates(const std::vector<double>& criteria, double gap_before, int residuals);

}  // namespace graintwin::diagnose
