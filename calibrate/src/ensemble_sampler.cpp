#include "ensemble_sampler.h"

#include <cmath>

#include "graintwin/core/error.h"

namespace graintwin::calibrate {
namespace {

// z with density proportional to 1/sqrt(z) on [1/a, a].
double stretchFactor(Rng& rng, double a) {
  const double u = (a - 1.0) * rng.uniform() + 1.0;
  return u * u / a;
}

// The walkers and their densities, updated one half at a time.
struct Ensemble {
  const std::function<double(const Eigen::VectorXd&)>& logDensity;
  Eigen::MatrixXd walkers;
  Eigen::VectorXd logP;
  EnsembleRun& run;

  void record(const Eigen::VectorXd& x, double logDensityAtX) {
    if (logDensityAtX > run.bestLogDensity) run.bestLogDensity = logDensityAtX, run.best = x;
  }

  // Stretches each walker of half `part` about a random walker of the other half (Goodman and
  // Weare's eq. 7, accepted with probability min(1, z^(d-1) p(y) / p(x))); returns the count
  // accepted.
  long updateHalf(int part, Rng& rng, double stretch) {
    const Eigen::Index half = walkers.rows() / 2, d = walkers.cols();
    const Eigen::Index first = part * half, otherFirst = (1 - part) * half;
    long accepted = 0;
    for (Eigen::Index k = first; k < first + half; ++k) {
      const auto j =
          otherFirst + static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(half)));
      const double z = stretchFactor(rng, stretch);
      const Eigen::VectorXd proposal =
          (walkers.row(j) + z * (walkers.row(k) - walkers.row(j))).transpose();
      const double logProposal = logDensity(proposal);
      const double logAccept = (static_cast<double>(d) - 1.0) * std::log(z) + logProposal - logP[k];
      if (std::isfinite(logProposal) && std::log(rng.uniform() + 1e-300) < logAccept) {
        walkers.row(k) = proposal.transpose();
        logP[k] = logProposal;
        record(proposal, logProposal);
        ++accepted;
      }
    }
    return accepted;
  }
};

}  // namespace

EnsembleRun runEnsembleSampler(const std::function<double(const Eigen::VectorXd&)>& logDensity,
                               Eigen::MatrixXd walkers, int burnIn, int steps, int thin, Rng& rng,
                               double stretch) {
  const Eigen::Index count = walkers.rows();
  GT_ASSERT(count >= 4 && count % 2 == 0 && steps >= 1 && thin >= 1 && burnIn >= 0);
  EnsembleRun run;
  run.bestLogDensity = -std::numeric_limits<double>::infinity();
  Ensemble ensemble{logDensity, std::move(walkers), Eigen::VectorXd(count), run};
  for (Eigen::Index k = 0; k < count; ++k) {
    ensemble.logP[k] = logDensity(ensemble.walkers.row(k).transpose());
    GT_ASSERT(std::isfinite(ensemble.logP[k]));
    ensemble.record(ensemble.walkers.row(k).transpose(), ensemble.logP[k]);
  }
  run.samples.resize((steps / thin) * count, ensemble.walkers.cols());
  long accepted = 0;
  Eigen::Index kept = 0;
  for (int step = 0; step < burnIn + steps; ++step) {
    long moved = ensemble.updateHalf(0, rng, stretch);  // in this order: both draw from rng
    moved += ensemble.updateHalf(1, rng, stretch);
    if (step < burnIn) continue;
    accepted += moved;
    if ((step - burnIn) % thin == thin - 1) {
      run.samples.middleRows(kept, count) = ensemble.walkers;
      kept += count;
    }
  }
  run.acceptanceRate = static_cast<double>(accepted) / (static_cast<double>(steps) * count);
  return run;
}

}  // namespace graintwin::calibrate
