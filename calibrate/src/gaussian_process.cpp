#include "graintwin/calibrate/gaussian_process.h"

#include <algorithm>
#include <cmath>

#include "gp_linear_algebra.h"
#include "graintwin/core/error.h"

namespace graintwin::calibrate {
namespace {

// dL/dtheta_k = 1/2 tr((alpha alpha^T - K^-1) dK/dtheta_k)  (R&W eq. 5.9); the mean's
// coefficients are at their optimum, so profiling them out adds no term.
Eigen::VectorXd likelihoodGradient(const GpData& data, const GpHyperparameters& hyper,
                                   const GpSolution& s, bool withNugget) {
  const Eigen::Index n = data.inputs.rows();
  const Eigen::Index d = data.inputs.cols();
  const Eigen::MatrixXd w =
      s.alpha * s.alpha.transpose() - s.cholesky.solve(Eigen::MatrixXd::Identity(n, n));
  const Matern52 kernel = kernelOf(hyper);
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(d + 1 + (withNugget ? 1 : 0));
  for (Eigen::Index a = 0; a < n; ++a) {
    for (Eigen::Index b = 0; b < a; ++b) {  // off-diagonal pairs, counted twice
      const Eigen::VectorXd xa = data.inputs.row(a).transpose();
      const Eigen::VectorXd xb = data.inputs.row(b).transpose();
      gradient.head(d) += w(a, b) * kernel.gradientLogLengthScales(xa, xb);
      gradient[d] += w(a, b) * kernel(xa, xb);
    }
  }
  gradient[d] += 0.5 * hyper.signalVariance * w.diagonal().sum();  // diagonal of s2 R is s2
  if (withNugget) gradient[d + 1] = 0.5 * hyper.nugget * w.diagonal().sum();
  return gradient;
}

void standardise(const Eigen::VectorXd& outputs, double& offset, double& scale) {
  offset = outputs.mean();
  const double n = static_cast<double>(outputs.size());
  const double variance = n > 1 ? (outputs.array() - offset).square().sum() / (n - 1) : 0.0;
  scale = std::sqrt(variance);
  if (!(scale > 1e-12 * std::max(1.0, std::abs(offset)))) scale = 1.0;
}

}  // namespace

double gpLogMarginalLikelihood(const GpData& data, const GpHyperparameters& hyper,
                               Eigen::VectorXd* gradient, bool withNuggetGradient) {
  const GpSolution s = solveGp(data, hyper);
  if (gradient) *gradient = likelihoodGradient(data, hyper, s, withNuggetGradient);
  return s.logLikelihood;
}

GaussianProcess::GaussianProcess(GpData data, GpHyperparameters hyper, double offset, double scale)
    : data_(std::move(data)), hyper_(std::move(hyper)), offset_(offset), scale_(scale) {
  kernel_ = kernelOf(hyper_);
  pointsByColumn_ = data_.inputs.transpose();
  GpSolution s = solveGp(data_, hyper_);
  cholesky_ = std::move(s.cholesky);
  alpha_ = std::move(s.alpha);
  beta_ = std::move(s.beta);
  kInvH_ = std::move(s.kInvH);
  gls_ = std::move(s.gls);
  logLikelihood_ = s.logLikelihood;
}

GaussianProcess GaussianProcess::withHyperparameters(const Eigen::MatrixXd& inputs,
                                                     const Eigen::VectorXd& outputs,
                                                     const Eigen::VectorXd& noiseVariance,
                                                     const GpHyperparameters& hyper,
                                                     MeanFunction mean) {
  GT_ASSERT(inputs.rows() == outputs.size() && noiseVariance.size() == outputs.size());
  double offset = 0.0, scale = 1.0;
  standardise(outputs, offset, scale);
  GpData data{inputs, (outputs.array() - offset) / scale, noiseVariance / (scale * scale), mean};
  return GaussianProcess(std::move(data), hyper, offset, scale);
}

Prediction GaussianProcess::predict(const Eigen::VectorXd& unit) const {
  const Eigen::VectorXd kStar = kernel_.crossCovariance(pointsByColumn_, unit);
  const Eigen::VectorXd h = meanBasis(unit, data_.mean);
  const double mean = h.dot(beta_) + kStar.dot(alpha_);
  const Eigen::VectorXd v = cholesky_.matrixL().solve(kStar);
  const Eigen::VectorXd r = h - kInvH_.transpose() * kStar;  // the mean's share of the variance
  const double variance = hyper_.signalVariance - v.squaredNorm() + r.dot(gls_.solve(r));
  return {offset_ + scale_ * mean, std::max(0.0, variance) * scale_ * scale_};
}

Eigen::VectorXd GaussianProcess::meanGradient(const Eigen::VectorXd& unit) const {
  Eigen::VectorXd gradient = kernel_.weightedGradient(pointsByColumn_, unit, alpha_);
  if (data_.mean == MeanFunction::linear) gradient += beta_.tail(unit.size());
  return scale_ * gradient;
}

GaussianProcess::LeaveOneOut GaussianProcess::leaveOneOut() const {
  const Eigen::Index n = data_.inputs.rows();
  const Eigen::VectorXd inverseDiagonal =
      cholesky_.solve(Eigen::MatrixXd::Identity(n, n)).diagonal();
  LeaveOneOut loo;
  loo.residuals = scale_ * alpha_.array() / inverseDiagonal.array();
  loo.variances = scale_ * scale_ / inverseDiagonal.array();
  return loo;
}

double GaussianProcess::leaveOneOutMeanSquaredZ() const {
  const LeaveOneOut loo = leaveOneOut();
  return (loo.residuals.array().square() / loo.variances.array()).mean();
}

GaussianProcess GaussianProcess::conditionedOn(const Eigen::VectorXd& x, double y,
                                               double noiseVariance) const {
  GpData data = data_;
  const Eigen::Index n = data.inputs.rows();
  data.inputs.conservativeResize(n + 1, Eigen::NoChange);
  data.inputs.row(n) = x.transpose();
  data.outputs.conservativeResize(n + 1);
  data.outputs[n] = (y - offset_) / scale_;
  data.noise.conservativeResize(n + 1);
  data.noise[n] = noiseVariance / (scale_ * scale_);
  return GaussianProcess(std::move(data), hyper_, offset_, scale_);
}

}  // namespace graintwin::calibrate
