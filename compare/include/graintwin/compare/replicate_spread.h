// The simulation's run-to-run scatter beside the measurement uncertainty (docs/compare.md,
// "Replicates"). A DEM pile of a few hundred grains is chaotic: runs that differ only in the
// seed differ by more than a measurement's uncertainty. N replicates (seeds) give the sample
// standard deviation s; the recording is one more realisation, so the difference
// d = mean(sim) - exp has the variance
//     u_c^2 = u_meas^2 + s^2 (1 + 1/N)
// (s^2: the recording's own scatter as a realisation; s^2 / N: the mean's). The coverage factor
// is Student's t at 97.5 % for the Welch-Satterthwaite degrees of freedom of u_c (GUM G.4):
//     nu = (N - 1) u_c^4 / (s^2 (1 + 1/N))^2, k = t_0.975(nu)
// so that |d| <= k u_c holds for about 95 % of parameter-correct comparisons, even with a few
// replicates (N = 4: k up to 3.18).
//
//   ReplicateSpread r = replicateSpread({sim_1, sim_2, sim_3, sim_4}, exp_value, u_exp);
//   r.normalised_residual;   // (mean - exp) / u_c
//
// calibration weighs its objective with the same numbers.
#pragma once

#include <cstddef>
#include <vector>

namespace graintwin::compare {

struct ReplicateSpread {
  size_t replicates = 0;               // N, values given
  double mean = 0;                     // mean of the values (their unit)
  double spread = 0;                   // sample standard deviation (N - 1); 0 when N = 1
  double measurement_uncertainty = 0;  // u_meas as given (same unit)
  double combined_uncertainty = 0;     // u_c = sqrt(u_meas^2 + s^2 (1 + 1/N)) (same unit)
  double residual = 0;                 // mean - measured (same unit)
  double normalised_residual = 0;      // residual / u_c (-); +-inf when u_c = 0, 0 when both 0
  double degrees_of_freedom = 0;       // Welch-Satterthwaite nu of u_c (-); inf without spread
  double coverage_factor = 0;          // k = t_0.975(nu) (-): 1.96 for nu = inf
  double expanded_uncertainty() const { return coverage_factor * combined_uncertainty; }
};

// The spread of `values` (one per replicate, at least one) against `measured` with its
// standard uncertainty `u_measured` (>= 0). Throws graintwin::Error on an empty `values`.
ReplicateSpread replicateSpread(const std::vector<double>& values, double measured,
                                double u_measured);

// The same from summary figures: a residual, u_meas, the replicates' standard deviation s and
// their number N (>= 1); for quantities that are not a plain mean (a profile RMSE against the
// mean profile, with s the RMS of the pointwise standard deviation). `mean` is left 0.
ReplicateSpread combinedSpread(double residual, double u_measured, double spread, size_t n);

// Student's t quantile at 0.975 for `dof` degrees of freedom (> 0; inf = 1.96): the table for
// whole dof up to 30 (a fractional dof rounded down, GUM G.4.1), linear in 1/dof above.
double studentT975(double dof);

}  // namespace graintwin::compare
