#include "graintwin/calibrate/objective.h"

#include <cmath>
#include <limits>

#include "graintwin/core/error.h"
#include "graintwin/core/student_t.h"
#include "key_location.h"

namespace graintwin::calibrate {

double totalVariance(const Target& t) {
  return t.measurementSd * t.measurementSd + t.scatterSd * t.scatterSd;
}

double posteriorVariance(const Target& t) {
  double inflation = 1.0;
  if (t.scatterDegreesOfFreedom >= 1) {
    const double ratio = stats::studentTQuantile(0.975, t.scatterDegreesOfFreedom) /
                         stats::studentTQuantile(0.975, std::numeric_limits<double>::infinity());
    inflation = ratio * ratio;
  }
  return t.measurementSd * t.measurementSd + inflation * t.scatterSd * t.scatterSd;
}

void validateTargets(const std::vector<Target>& targets) {
  GT_REQUIRE_INPUT(!targets.empty(), keyLocation("targets"),
                   "a calibration needs at least one observable to fit");
  for (const Target& t : targets) {
    const InputLocation where = keyLocation(t.name);
    GT_REQUIRE_INPUT(std::isfinite(t.value), where, "the recording's value is not finite");
    GT_REQUIRE_INPUT(t.measurementSd >= 0.0 && t.scatterSd >= 0.0 &&
                         std::isfinite(t.measurementSd) && std::isfinite(t.scatterSd),
                     where, "uncertainties must be finite and >= 0");
    GT_REQUIRE_INPUT(totalVariance(t) > 0.0, where,
                     "needs a measurement uncertainty or a run-to-run scatter above zero");
  }
  const std::vector<int> first = sharedObservableOf(targets);
  for (size_t i = 0; i < targets.size(); ++i)
    GT_REQUIRE_INPUT(targets[i].scatterSd == targets[static_cast<size_t>(first[i])].scatterSd,
                     keyLocation(targets[i].name),
                     "shares observable '" + targets[i].observable + "' with " +
                         targets[static_cast<size_t>(first[i])].name +
                         " but states another run-to-run scatter (one simulation has one)");
}

std::vector<int> sharedObservableOf(const std::vector<Target>& targets) {
  std::vector<int> first(targets.size());
  for (size_t i = 0; i < targets.size(); ++i) {
    first[i] = static_cast<int>(i);
    if (targets[i].observable.empty()) continue;
    for (size_t j = 0; j < i; ++j)
      if (targets[j].observable == targets[i].observable) {
        first[i] = static_cast<int>(j);
        break;
      }
  }
  return first;
}

double misfit(const std::vector<Target>& targets, const Eigen::VectorXd& observables) {
  GT_ASSERT(observables.size() == static_cast<Eigen::Index>(targets.size()));
  double sum = 0.0;
  for (size_t i = 0; i < targets.size(); ++i) {
    const double r = observables[static_cast<Eigen::Index>(i)] - targets[i].value;
    sum += r * r / totalVariance(targets[i]);
  }
  return sum;
}

double misfitScatter(const std::vector<Target>& targets) {
  double sum = 0.0;
  for (const Target& t : targets) sum += t.scatterSd * t.scatterSd / totalVariance(t);
  return sum;
}

}  // namespace graintwin::calibrate
