// Nelder-Mead simplex minimisation inside the unit cube (points are clamped to [0, 1]^d),
// for the acquisition function, whose gradient is not worth deriving. Deterministic.
// Internal to calibrate.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace graintwin::calibrate {

struct NelderMeadResult {
  Eigen::VectorXd x;
  double value = 0.0;
};

// Minimises f from `start` with an initial simplex of edge `initialStep`.
NelderMeadResult minimiseNelderMeadInCube(const std::function<double(const Eigen::VectorXd&)>& f,
                                          const Eigen::VectorXd& start, double initialStep,
                                          int maxEvaluations);

}  // namespace graintwin::calibrate
