// An exact "surrogate" for the tests: a known function of the unit coordinates with zero
// variance and a central-difference gradient.
#pragma once

#include <functional>

#include "graintwin/calibrate/surrogate.h"

namespace graintwin::calibrate::testing {

class AnalyticSurrogate : public Surrogate {
 public:
  explicit AnalyticSurrogate(std::function<double(const Eigen::VectorXd&)> f) : f_(std::move(f)) {}
  Prediction predict(const Eigen::VectorXd& u) const override { return {f_(u), 0.0}; }
  Eigen::VectorXd meanGradient(const Eigen::VectorXd& u) const override {
    Eigen::VectorXd g(u.size());
    for (Eigen::Index j = 0; j < u.size(); ++j) {
      Eigen::VectorXd a = u, b = u;
      a[j] += 1e-6;
      b[j] -= 1e-6;
      g[j] = (f_(a) - f_(b)) / 2e-6;
    }
    return g;
  }

 private:
  std::function<double(const Eigen::VectorXd&)> f_;
};

}  // namespace graintwin::calibrate::testing
