#include "graintwin/calibrate/matern52.h"

#include <cmath>

namespace graintwin::calibrate {
namespace {

const double kSqrt5 = std::sqrt(5.0);

// s2 5/3 (1 + sqrt5 r) exp(-sqrt5 r): the common factor of both gradients.
double gradientFactor(double variance, double r) {
  return variance * (5.0 / 3.0) * (1.0 + kSqrt5 * r) * std::exp(-kSqrt5 * r);
}

}  // namespace

double Matern52::operator()(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  const double r = ((a - b).array() / lengthScales.array()).matrix().norm();
  return variance * (1.0 + kSqrt5 * r + (5.0 / 3.0) * r * r) * std::exp(-kSqrt5 * r);
}

Eigen::VectorXd Matern52::gradientLogLengthScales(const Eigen::VectorXd& a,
                                                  const Eigen::VectorXd& b) const {
  const Eigen::ArrayXd scaled = (a - b).array() / lengthScales.array();
  const double r = scaled.matrix().norm();
  return gradientFactor(variance, r) * scaled.square().matrix();
}

Eigen::VectorXd Matern52::gradientFirst(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  const Eigen::ArrayXd scaled = (a - b).array() / lengthScales.array();
  const double r = scaled.matrix().norm();
  return -gradientFactor(variance, r) * (scaled / lengthScales.array()).matrix();
}

namespace {

// (x - p_i) / l for every column, and r_i = |(x - p_i) / l|.
Eigen::ArrayXXd scaledDifferences(const Eigen::MatrixXd& points, const Eigen::VectorXd& x,
                                  const Eigen::VectorXd& lengthScales) {
  return (points.colwise() - x).array().colwise() / lengthScales.array();
}

}  // namespace

Eigen::VectorXd Matern52::crossCovariance(const Eigen::MatrixXd& points,
                                          const Eigen::VectorXd& x) const {
  const Eigen::ArrayXd r =
      scaledDifferences(points, x, lengthScales).matrix().colwise().norm().transpose().array();
  return (variance * (1.0 + kSqrt5 * r + (5.0 / 3.0) * r.square()) * (-kSqrt5 * r).exp()).matrix();
}

Eigen::VectorXd Matern52::weightedGradient(const Eigen::MatrixXd& points, const Eigen::VectorXd& x,
                                           const Eigen::VectorXd& weights) const {
  const Eigen::ArrayXXd scaled = scaledDifferences(points, x, lengthScales);  // (p - x) / l
  const Eigen::ArrayXd r = scaled.matrix().colwise().norm().transpose().array();
  const Eigen::ArrayXd factor =
      variance * (5.0 / 3.0) * (1.0 + kSqrt5 * r) * (-kSqrt5 * r).exp() * weights.array();
  // d k / d x = factor (p - x) / l^2.
  return ((scaled.matrix() * factor.matrix()).array() / lengthScales.array()).matrix();
}

}  // namespace graintwin::calibrate
