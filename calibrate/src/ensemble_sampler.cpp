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

}  // namespace

EnsembleRun runEnsembleSampler(const std::function<double(const Eigen::VectorXd&)>& logDensity,
                               Eigen::MatrixXd walkers, int burnIn, int steps, int thin, Rng& rng,
                               double stretch) {
  const Eigen::Index count = walkers.rows();
  const Eigen::Index d = walkers.cols();
  GT_ASSERT(count >= 4 && count % 2 == 0 && steps >= 1 && thin >= 1 && burnIn >= 0);
  Eigen::VectorXd logP(count);
  EnsembleRun run;
  run.bestLogDensity = -std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < count; ++k) {
    logP[k] = logDensity(walkers.row(k).transpose());
    GT_ASSERT(std::isfinite(logP[k]));
    if (logP[k] > run.bestLogDensity) run.bestLogDensity = logP[k], run.best = walkers.row(k);
  }
  run.samples.resize((steps / thin) * count, d);
  const Eigen::Index half = count / 2;
  long accepted = 0;
  Eigen::Index kept = 0;
  for (int step = 0; step < burnIn + steps; ++step) {
    for (int part = 0; part < 2; ++part) {
      const Eigen::Index first = part * half, otherFirst = (1 - part) * half;
      for (Eigen::Index k = first; k < first + half; ++k) {
        const auto j =
            otherFirst + static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(half)));
        const double z = stretchFactor(rng, stretch);
        const Eigen::VectorXd proposal =
            (walkers.row(j) + z * (walkers.row(k) - walkers.row(j))).transpose();
        const double logProposal = logDensity(proposal);
        const double logAccept =
            (static_cast<double>(d) - 1.0) * std::log(z) + logProposal - logP[k];
        if (std::isfinite(logProposal) && std::log(rng.uniform() + 1e-300) < logAccept) {
          walkers.row(k) = proposal.transpose();
          logP[k] = logProposal;
          if (step >= burnIn) ++accepted;
          if (logProposal > run.bestLogDensity)
            run.bestLogDensity = logProposal, run.best = proposal;
        }
      }
    }
    if (step >= burnIn && (step - burnIn) % thin == thin - 1 && kept < run.samples.rows()) {
      run.samples.middleRows(kept, count) = walkers;
      kept += count;
    }
  }
  run.samples.conservativeResize(kept, d);
  run.acceptanceRate = static_cast<double>(accepted) / (static_cast<double>(steps) * count);
  return run;
}

}  // namespace graintwin::calibrate
