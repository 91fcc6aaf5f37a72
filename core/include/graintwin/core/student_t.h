// Student's t distribution: the cumulative probability and its quantile for any probability
// and any (real) degrees of freedom: coverage factors at levels other than 95 % (compare's
// family-wise verdict) and for scatters estimated from few seeds (calibrate's posterior and
// sensitivity intervals). studentT975 (compare/replicate_spread.h) keeps the GUM's rounded
// table for the per-metric verdicts; this is the exact function behind it.
//
//   studentTQuantile(0.975, 4);    // 2.7764
//   studentTQuantile(0.995, inf);  // 2.5758, the normal quantile
#pragma once

namespace graintwin::stats {

// P(T <= t) for T with `dof` (> 0; +inf: the standard normal) degrees of freedom.
double studentTCdf(double t, double dof);

// The t with P(T <= t) = p, p in (0, 1) (graintwin::Error outside), |error| < 1e-10.
double studentTQuantile(double p, double dof);

}  // namespace graintwin::stats
