// The posterior over the parameters given the targets and the observables' surrogates.
//
// Prior: uniform on the unit cube (uniform in each parameter, or in its logarithm for a log
// scale). Likelihood: Gaussian, for a target alone
//   ln p(y_i | u) = -1/2 (y_i - mu_i(u))^2 / v_i(u) - 1/2 ln(2 pi v_i(u)),
//   v_i(u) = measurementSd_i^2 + scatterSd_i^2 + var_i(u),
// where var_i is the surrogate's own variance: where the surrogate is unsure, the posterior
// is wider instead of trusting a guess. Targets given the same surrogate (the same pointer:
// repeat recordings of one test) share its error: their joint covariance is
// diag(sigma_k^2) + var(u) 1 1^T (Sherman-Morrison), so three recordings shrink the recordings'
// noise by sqrt 3 but not the surrogate's. Sampled by an affine-invariant ensemble (seeded,
// deterministic), started from the best points of a scrambled Sobol' scan of the cube.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "graintwin/calibrate/objective.h"
#include "graintwin/calibrate/parameter_space.h"
#include "graintwin/calibrate/surrogate.h"

namespace graintwin::calibrate {

struct SamplerOptions {
  int walkers = 0;    // 0: max(16, 4 d), rounded up to even
  int burnIn = 1000;  // ensemble steps discarded
  int steps = 2500;   // ensemble steps kept (every thin-th)
  int thin = 5;
  int initialScan = 2048;  // Sobol' points scanned for the starting walkers
};

struct ParameterEstimate {
  std::string name;
  double median = 0.0;  // the best estimate, in the parameter's unit
  double mode = 0.0;    // the highest posterior density found, same unit
  double lo95 = 0.0;    // 2.5 % quantile, same unit
  double hi95 = 0.0;    // 97.5 % quantile, same unit
};

struct Posterior {
  std::vector<ParameterEstimate> parameters;
  Eigen::VectorXd medianUnit;      // unit cube
  Eigen::VectorXd modeUnit;        // unit cube
  Eigen::VectorXd meanUnit;        // unit cube
  Eigen::MatrixXd covarianceUnit;  // unit cube coordinates
  Eigen::MatrixXd correlation;     // d x d
  Eigen::MatrixXd samplesUnit;     // rows: posterior draws, unit cube
  double acceptanceRate = 0.0;
};

// ln p(y | u) as above; -infinity outside the unit cube. One surrogate per target (the same
// pointer for targets that share an observable).
double logLikelihood(const std::vector<const Surrogate*>& surrogates,
                     const std::vector<Target>& targets, const Eigen::VectorXd& unit);

Posterior samplePosterior(const ParameterSpace& space,
                          const std::vector<const Surrogate*>& surrogates,
                          const std::vector<Target>& targets, std::uint64_t seed,
                          const SamplerOptions& options = {});

// Summary statistics of draws in the unit cube (quantiles, moments, correlation); `modeUnit`
// is the draw of highest density, found by the caller.
Posterior summarisePosterior(const ParameterSpace& space, Eigen::MatrixXd samplesUnit,
                             const Eigen::VectorXd& modeUnit);

}  // namespace graintwin::calibrate
