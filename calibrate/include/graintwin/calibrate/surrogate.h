// A model of one observable as a function of the parameters' unit-cube coordinates: what the
// posterior and the identifiability verdicts need from a Gaussian process (or, in tests, from an
// exact analytic model).
#pragma once

#include <Eigen/Core>

namespace graintwin::calibrate {

struct Prediction {
  double mean = 0.0;  // the observable's expected value, in its unit
  double variance =
      0.0;  // the surrogate's own uncertainty about that mean (not run scatter), unit^2
};

class Surrogate {
 public:
  virtual ~Surrogate() = default;
  virtual Prediction predict(const Eigen::VectorXd& unit) const = 0;
  // d mean / d u_j: the observable's sensitivity to each unit coordinate.
  virtual Eigen::VectorXd meanGradient(const Eigen::VectorXd& unit) const = 0;
};

}  // namespace graintwin::calibrate
