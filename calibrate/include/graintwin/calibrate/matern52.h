// The Matern 5/2 covariance with one length scale per input (automatic relevance
// determination):  k(a, b) = s2 (1 + sqrt5 r + 5/3 r^2) exp(-sqrt5 r),
// r^2 = sum_j (a_j - b_j)^2 / l_j^2.  Twice differentiable, so the surrogate's mean has a
// gradient (the sensitivities) without the squared exponential's unrealistic smoothness.
#pragma once

#include <Eigen/Core>

namespace graintwin::calibrate {

struct Matern52 {
  Eigen::VectorXd lengthScales;  // l_j, in the inputs' units (the unit cube), > 0
  double variance = 1.0;         // s2, in the output's unit squared

  double operator()(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  // d k / d ln l_j for every j: s2 5/3 (1 + sqrt5 r) exp(-sqrt5 r) (a_j - b_j)^2 / l_j^2.
  Eigen::VectorXd gradientLogLengthScales(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
  // d k / d a: -s2 5/3 (1 + sqrt5 r) exp(-sqrt5 r) (a - b) / l^2 (zero at a = b).
  Eigen::VectorXd gradientFirst(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

  // k(x, p_i) for every column p_i of `points` (d x n): one vectorised pass.
  Eigen::VectorXd crossCovariance(const Eigen::MatrixXd& points, const Eigen::VectorXd& x) const;
  // sum_i w_i d k(x, p_i) / d x, the gradient of a weighted sum of cross-covariances.
  Eigen::VectorXd weightedGradient(const Eigen::MatrixXd& points, const Eigen::VectorXd& x,
                                   const Eigen::VectorXd& weights) const;
};

}  // namespace graintwin::calibrate
