// Step 2 of a diagnosis (docs/diagnose.md): is what remains of the gap after calibration larger
// than the measurement uncertainty and the run-to-run scatter? The twin of the calibrated set
// runs with a seed of its own, so at the right physics its normalised residuals are independent
// standard normal variables and their sum of squares is chi-square with one degree of freedom
// per residual. The p-value is the chance of a gap at least this large from noise alone.
#pragma once

#include <string>
#include <vector>

#include "graintwin/diagnose/residuals.h"

namespace graintwin::diagnose {

struct Adequacy {
  double chi_square = 0;  // sum z^2, -
  int dof = 0;            // degrees of freedom: the residuals' count
  double p_value = 1;     // P(chi-square_dof >= chi_square), -
  double alpha = 0.01;    // the test's level: below it, something is missing
  bool adequate = true;   // p_value >= alpha (or no residual at all)
  std::string text;       // the verdict in plain words
};

// The chi-square test of `residuals` at level `alpha` (0 < alpha < 1).
Adequacy testAdequacy(const std::vector<Residual>& residuals, double alpha = 0.01);

}  // namespace graintwin::diagnose
