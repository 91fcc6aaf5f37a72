// Limited-memory BFGS for smooth unconstrained minimisation, with a backtracking line search
// on the Armijo condition (Nocedal and Wright, Numerical Optimization, algorithms 7.4 and 3.1).
// Internal to calibrate: the GP's hyperparameters are fitted with it.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace graintwin::calibrate {

// Returns f(x) and writes its gradient into `gradient`. May return +inf or NaN where f is not
// defined; the line search then steps back.
using ValueAndGradient = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)>;

struct LbfgsOptions {
  int maxIterations = 200;
  int memory = 8;
  double gradientTolerance = 1e-6;  // stop when |g|_inf < this
  double valueTolerance = 1e-10;    // stop when the relative decrease of f is below this
};

struct LbfgsResult {
  Eigen::VectorXd x;
  double value = 0.0;
  int iterations = 0;
};

LbfgsResult minimiseLbfgs(const ValueAndGradient& f, Eigen::VectorXd start,
                          const LbfgsOptions& options = {});

}  // namespace graintwin::calibrate
