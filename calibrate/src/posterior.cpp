#include "graintwin/calibrate/posterior.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "ensemble_sampler.h"
#include "graintwin/calibrate/sobol.h"
#include "graintwin/core/error.h"

namespace graintwin::calibrate {
namespace {

bool insideCube(const Eigen::VectorXd& u) {
  return (u.array() >= 0.0).all() && (u.array() <= 1.0).all();
}

// The `count` best points of a scrambled Sobol' scan, as the ensemble's starting walkers.
Eigen::MatrixXd startingWalkers(const std::function<double(const Eigen::VectorXd&)>& logDensity,
                                int dimension, int count, int scan, std::uint64_t seed) {
  const Eigen::MatrixXd points = SobolSequence(dimension, deriveSeed(seed, 0x5CA)).points(0, scan);
  std::vector<double> values(static_cast<size_t>(scan));
  for (int i = 0; i < scan; ++i)
    values[static_cast<size_t>(i)] = logDensity(points.row(i).transpose());
  std::vector<int> order(static_cast<size_t>(scan));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return values[static_cast<size_t>(a)] > values[static_cast<size_t>(b)];
  });
  Eigen::MatrixXd walkers(count, dimension);
  for (int k = 0; k < count; ++k) walkers.row(k) = points.row(order[static_cast<size_t>(k)]);
  return walkers;
}

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
}

}  // namespace

double logLikelihood(const std::vector<const Surrogate*>& surrogates,
                     const std::vector<Target>& targets, const Eigen::VectorXd& unit) {
  GT_ASSERT(surrogates.size() == targets.size());
  if (!insideCube(unit)) return -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (size_t i = 0; i < targets.size(); ++i) {
    const auto first = surrogates.begin() + static_cast<long>(i);
    if (std::find(surrogates.begin(), first, surrogates[i]) != first)
      continue;  // counted with the first target of its surrogate
    const Prediction p = surrogates[i]->predict(unit);
    // Sums over the targets sharing this surrogate, weights 1 / sigma_k^2.
    double weight = 0.0, weightedResidual = 0.0, weightedSquares = 0.0, logVariances = 0.0;
    int count = 0;
    for (size_t k = i; k < targets.size(); ++k) {
      if (surrogates[k] != surrogates[i]) continue;
      const double variance = posteriorVariance(targets[k]);
      const double r = targets[k].value - p.mean;
      weight += 1.0 / variance;
      weightedResidual += r / variance;
      weightedSquares += r * r / variance;
      logVariances += std::log(variance);
      ++count;
    }
    const double shared = 1.0 + p.variance * weight;
    sum += -0.5 * (weightedSquares - p.variance * weightedResidual * weightedResidual / shared) -
           0.5 * (logVariances + std::log(shared) + count * std::log(2.0 * std::numbers::pi));
  }
  return sum;
}

Posterior summarisePosterior(const ParameterSpace& space, Eigen::MatrixXd samplesUnit,
                             const Eigen::VectorXd& modeUnit) {
  const int d = space.dimension();
  GT_ASSERT(samplesUnit.cols() == d && samplesUnit.rows() >= 2);
  Posterior post;
  post.modeUnit = modeUnit;
  post.meanUnit = samplesUnit.colwise().mean().transpose();
  const Eigen::MatrixXd centred = samplesUnit.rowwise() - post.meanUnit.transpose();
  post.covarianceUnit = centred.transpose() * centred / static_cast<double>(samplesUnit.rows() - 1);
  const Eigen::VectorXd sd = post.covarianceUnit.diagonal().cwiseSqrt().cwiseMax(1e-300);
  post.correlation = post.covarianceUnit.array() / (sd * sd.transpose()).array();
  post.medianUnit.resize(d);
  for (int j = 0; j < d; ++j) {
    std::vector<double> column(samplesUnit.col(j).data(),
                               samplesUnit.col(j).data() + samplesUnit.rows());
    post.medianUnit[j] = quantile(column, 0.5);
    ParameterEstimate e;
    e.name = space.parameter(j).name;
    e.median = space.fromUnit(j, post.medianUnit[j]);
    e.mode = space.fromUnit(j, modeUnit[j]);
    e.lo95 = space.fromUnit(j, quantile(column, 0.025));
    e.hi95 = space.fromUnit(j, quantile(column, 0.975));
    post.parameters.push_back(e);
  }
  post.samplesUnit = std::move(samplesUnit);
  return post;
}

Posterior samplePosterior(const ParameterSpace& space,
                          const std::vector<const Surrogate*>& surrogates,
                          const std::vector<Target>& targets, std::uint64_t seed,
                          const SamplerOptions& options) {
  const int d = space.dimension();
  int walkers = options.walkers > 0 ? options.walkers : std::max(16, 4 * d);
  walkers += walkers % 2;
  GT_ASSERT(options.initialScan >= walkers);
  auto logDensity = [&](const Eigen::VectorXd& u) { return logLikelihood(surrogates, targets, u); };
  Rng rng(deriveSeed(seed, 0x3C3C));
  const EnsembleRun run = runEnsembleSampler(
      logDensity, startingWalkers(logDensity, d, walkers, options.initialScan, seed),
      options.burnIn, options.steps, options.thin, rng);
  Posterior post = summarisePosterior(space, run.samples, run.best);
  post.acceptanceRate = run.acceptanceRate;
  return post;
}

}  // namespace graintwin::calibrate
