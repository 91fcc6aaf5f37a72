#include "graintwin/calibrate/calibrator.h"

#include <cmath>
#include <limits>

#include "graintwin/calibrate/latin_hypercube.h"
#include "graintwin/calibrate/random.h"
#include "graintwin/calibrate/sobol.h"
#include "graintwin/core/error.h"
#include "key_location.h"

namespace graintwin::calibrate {
namespace {

int defaultDesignSize(int d) {
  int n = 4;
  while (n < 3 * d + 1) n *= 2;
  return n;
}

Eigen::MatrixXd designPoints(DesignKind kind, int d, int count, std::uint64_t seed) {
  if (kind == DesignKind::maximinLatinHypercube) return maximinLatinHypercube(d, count, seed);
  return sobolDesign(d, count, seed);
}

// A tolerance for "inside the range": the round trip through the unit cube.
bool insideRange(double unit) {
  return unit >= -1e-9 && unit <= 1.0 + 1e-9;
}

}  // namespace

Calibrator::Calibrator(ParameterSpace space, std::vector<Target> targets, std::uint64_t seed,
                       CalibratorOptions options)
    : space_(std::move(space)),
      targets_(std::move(targets)),
      seed_(seed),
      options_(std::move(options)) {
  validateTargets(targets_);
  GT_REQUIRE_INPUT(space_.dimension() <= SobolSequence::maxDimension, keyLocation("param"),
                   "at most " + std::to_string(SobolSequence::maxDimension) +
                       " parameters can be calibrated at once, found " +
                       std::to_string(space_.dimension()));
  designSize_ =
      options_.designSize > 0 ? options_.designSize : defaultDesignSize(space_.dimension());
  GT_REQUIRE_INPUT(designSize_ >= 2, keyLocation("design_size"),
                   "the start design needs at least 2 runs, found " + std::to_string(designSize_));
  design_ = designPoints(options_.design, space_.dimension(), designSize_, seed_);
}

void Calibrator::tell(const Run& run) {
  GT_REQUIRE_INPUT(run.parameters.size() == space_.dimension(), keyLocation("run.parameters"),
                   "expected " + std::to_string(space_.dimension()) + " parameter values, found " +
                       std::to_string(run.parameters.size()));
  GT_REQUIRE_INPUT(run.observables.size() == static_cast<Eigen::Index>(targets_.size()),
                   keyLocation("run.observables"),
                   "expected " + std::to_string(targets_.size()) + " observables, found " +
                       std::to_string(run.observables.size()));
  for (int j = 0; j < space_.dimension(); ++j)
    GT_REQUIRE_INPUT(
        std::isfinite(run.parameters[j]) && insideRange(space_.toUnit(j, run.parameters[j])),
        keyLocation(space_.parameter(j).name),
        "value " + std::to_string(run.parameters[j]) + " is outside the range");
  const std::vector<int> first = sharedObservableOf(targets_);
  for (size_t i = 0; i < targets_.size(); ++i) {
    const double value = run.observables[static_cast<Eigen::Index>(i)];
    GT_REQUIRE_INPUT(std::isfinite(value), keyLocation(targets_[i].name),
                     "the run's value is not finite");
    GT_REQUIRE_INPUT(value == run.observables[first[i]], keyLocation(targets_[i].name),
                     "shares observable '" + targets_[i].observable +
                         "' but the run reports another value than for " +
                         targets_[static_cast<size_t>(first[i])].name);
  }
  runs_.push_back(run);
}

Eigen::MatrixXd Calibrator::unitInputs() const {
  Eigen::MatrixXd x(static_cast<Eigen::Index>(runs_.size()), space_.dimension());
  for (size_t r = 0; r < runs_.size(); ++r)
    x.row(static_cast<Eigen::Index>(r)) =
        space_.toUnit(runs_[r].parameters).cwiseMax(0.0).cwiseMin(1.0).transpose();
  return x;
}

Eigen::MatrixXd Calibrator::pendingUnits(const std::vector<Eigen::VectorXd>& pending) const {
  Eigen::MatrixXd x(static_cast<Eigen::Index>(pending.size()), space_.dimension());
  for (size_t r = 0; r < pending.size(); ++r) {
    GT_ASSERT(pending[r].size() == space_.dimension());
    x.row(static_cast<Eigen::Index>(r)) =
        space_.toUnit(pending[r]).cwiseMax(0.0).cwiseMin(1.0).transpose();
  }
  return x;
}

GaussianProcess Calibrator::misfitSurrogate() const {
  GT_ASSERT(runs_.size() >= 2);
  Eigen::VectorXd y(static_cast<Eigen::Index>(runs_.size()));
  for (size_t r = 0; r < runs_.size(); ++r)
    y[static_cast<Eigen::Index>(r)] =
        std::log(misfit(targets_, runs_[r].observables) + options_.acquisition.shift);
  return GaussianProcess::fit(unitInputs(), y, Eigen::VectorXd::Zero(y.size()), options_.misfitGp);
}

std::vector<std::shared_ptr<const GaussianProcess>> Calibrator::observableSurrogates() const {
  GT_ASSERT(runs_.size() >= 2);
  GpOptions gpOptions = options_.observableGp;
  if (static_cast<int>(runs_.size()) <= space_.dimension() + 2)
    gpOptions.mean = MeanFunction::constant;
  const Eigen::MatrixXd x = unitInputs();
  const std::vector<int> first = sharedObservableOf(targets_);
  std::vector<std::shared_ptr<const GaussianProcess>> surrogates;
  for (size_t i = 0; i < targets_.size(); ++i) {
    if (first[i] != static_cast<int>(i)) {
      surrogates.push_back(surrogates[static_cast<size_t>(first[i])]);
      continue;
    }
    Eigen::VectorXd y(x.rows());
    for (size_t r = 0; r < runs_.size(); ++r)
      y[static_cast<Eigen::Index>(r)] = runs_[r].observables[static_cast<Eigen::Index>(i)];
    const Eigen::VectorXd noise =
        Eigen::VectorXd::Constant(x.rows(), targets_[i].scatterSd * targets_[i].scatterSd);
    surrogates.push_back(
        std::make_shared<const GaussianProcess>(GaussianProcess::fit(x, y, noise, gpOptions)));
  }
  return surrogates;
}

std::vector<Eigen::VectorXd> Calibrator::ask(int count,
                                             const std::vector<Eigen::VectorXd>& pending) const {
  GT_ASSERT(count >= 0);
  std::vector<Eigen::VectorXd> batch;
  int issued = static_cast<int>(runs_.size() + pending.size());
  while (static_cast<int>(batch.size()) < count && issued < designSize_)
    batch.push_back(space_.fromUnit(design_.row(issued++).transpose()));
  const int remaining = count - static_cast<int>(batch.size());
  if (remaining == 0) return batch;
  std::vector<Eigen::VectorXd> stillPending = pending;
  stillPending.insert(stillPending.end(), batch.begin(), batch.end());
  if (runs_.size() < 2) {  // nothing to model yet: more design points beyond the design
    const Eigen::MatrixXd extra =
        designPoints(options_.design, space_.dimension(), issued + remaining, seed_ ^ 0xE7);
    for (int k = 0; k < remaining; ++k)
      batch.push_back(space_.fromUnit(extra.row(issued + k).transpose()));
    return batch;
  }
  const std::uint64_t batchSeed = deriveSeed(seed_, 1000 + runs_.size());
  for (const Proposal& p : proposeBatch(misfitSurrogate(), pendingUnits(stillPending), remaining,
                                        batchSeed, options_.acquisition))
    batch.push_back(space_.fromUnit(p.unit));
  return batch;
}

double Calibrator::expectedImprovementLeft() const {
  if (static_cast<int>(runs_.size()) < designSize_) return std::numeric_limits<double>::infinity();
  const std::uint64_t batchSeed = deriveSeed(seed_, 1000 + runs_.size());
  return proposeBatch(misfitSurrogate(), Eigen::MatrixXd(0, space_.dimension()), 1, batchSeed,
                      options_.acquisition)
      .front()
      .expectedImprovement;
}

bool Calibrator::converged(double fraction) const {
  const int afterDesign = static_cast<int>(runs_.size()) - designSize_;
  if (afterDesign < std::max(2, space_.dimension())) return false;
  return expectedGainBelowScatter(expectedImprovementLeft(), misfitScatter(targets_), fraction);
}

Posterior Calibrator::posterior() const {
  GT_ASSERT(static_cast<int>(runs_.size()) >= std::min(designSize_, 2));
  const auto surrogates = observableSurrogates();
  std::vector<const Surrogate*> pointers;
  for (const auto& s : surrogates) pointers.push_back(s.get());
  return samplePosterior(space_, pointers, targets_, deriveSeed(seed_, 7), options_.sampler);
}

std::vector<Verdict> Calibrator::verdicts(const Posterior& posterior,
                                          const Sensitivities& candidates) const {
  const auto surrogates = observableSurrogates();
  std::vector<const Surrogate*> pointers;
  for (const auto& s : surrogates) pointers.push_back(s.get());
  return identifiabilityVerdicts(
      space_, posterior, sensitivitiesAt(pointers, targets_, posterior.medianUnit), candidates);
}

}  // namespace graintwin::calibrate
