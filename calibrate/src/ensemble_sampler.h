// Goodman and Weare's affine-invariant ensemble sampler (Commun. Appl. Math. Comput. Sci. 5
// (2010) 65-80) with the stretch move, updating the two halves of the ensemble in turn (as in
// emcee). Affine invariance makes it indifferent to the posterior's scale and to the long
// straight ridges that unidentifiable parameters make. Internal to calibrate.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "graintwin/calibrate/random.h"

namespace graintwin::calibrate {

struct EnsembleRun {
  Eigen::MatrixXd samples;      // rows: the kept states of all walkers, after burn-in
  double acceptanceRate = 0.0;  // over the kept steps
  Eigen::VectorXd best;         // the highest-density state visited
  double bestLogDensity = 0.0;
};

// `walkers` rows are the starting states (at least 2 x dimension + 2 recommended, an even
// count); each must have a finite log density.
EnsembleRun runEnsembleSampler(const std::function<double(const Eigen::VectorXd&)>& logDensity,
                               Eigen::MatrixXd walkers, int burnIn, int steps, int thin, Rng& rng,
                               double stretch = 2.0);

}  // namespace graintwin::calibrate
