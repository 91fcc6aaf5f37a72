#include "gp_linear_algebra.h"

#include <cmath>
#include <numbers>

#include "graintwin/core/error.h"

namespace graintwin::calibrate {
namespace {

Eigen::LLT<Eigen::MatrixXd> choleskyWithJitter(const Eigen::MatrixXd& k, double signalVariance) {
  Eigen::LLT<Eigen::MatrixXd> llt(k);
  double jitter = 1e-10 * signalVariance;
  while (llt.info() != Eigen::Success) {
    if (jitter > 1e-4 * signalVariance)
      throw Error("Gaussian process: covariance matrix not positive definite", GT_CODE_LOCATION);
    llt.compute(k + jitter * Eigen::MatrixXd::Identity(k.rows(), k.cols()));
    jitter *= 10.0;
  }
  return llt;
}

}  // namespace

Eigen::VectorXd meanBasis(const Eigen::VectorXd& x, MeanFunction mean) {
  if (mean == MeanFunction::constant) return Eigen::VectorXd::Ones(1);
  Eigen::VectorXd h(x.size() + 1);
  h[0] = 1.0;
  h.tail(x.size()) = x.array() - 0.5;
  return h;
}

Eigen::MatrixXd meanBasisMatrix(const Eigen::MatrixXd& inputs, MeanFunction mean) {
  const Eigen::Index p = mean == MeanFunction::constant ? 1 : inputs.cols() + 1;
  Eigen::MatrixXd h(inputs.rows(), p);
  for (Eigen::Index i = 0; i < inputs.rows(); ++i)
    h.row(i) = meanBasis(inputs.row(i).transpose(), mean).transpose();
  return h;
}

Matern52 kernelOf(const GpHyperparameters& hyper) {
  return Matern52{hyper.lengthScales, hyper.signalVariance};
}

Eigen::MatrixXd covarianceMatrix(const GpData& data, const GpHyperparameters& hyper) {
  const Matern52 kernel = kernelOf(hyper);
  const Eigen::Index n = data.inputs.rows();
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index a = 0; a < n; ++a) {
    for (Eigen::Index b = 0; b <= a; ++b) {
      k(a, b) = kernel(data.inputs.row(a).transpose(), data.inputs.row(b).transpose());
      k(b, a) = k(a, b);
    }
    k(a, a) += data.noise[a] + hyper.nugget;
  }
  return k;
}

GpSolution solveGp(const GpData& data, const GpHyperparameters& hyper) {
  GpSolution s;
  s.cholesky = choleskyWithJitter(covarianceMatrix(data, hyper), hyper.signalVariance);
  s.basis = meanBasisMatrix(data.inputs, data.mean);
  GT_ASSERT(s.basis.rows() > s.basis.cols());
  s.kInvH = s.cholesky.solve(s.basis);
  s.gls.compute(s.basis.transpose() * s.kInvH);
  GT_ASSERT(s.gls.info() == Eigen::Success);
  s.beta = s.gls.solve(s.kInvH.transpose() * data.outputs);
  const Eigen::VectorXd residual = data.outputs - s.basis * s.beta;
  s.alpha = s.cholesky.solve(residual);
  const double logDet = 2.0 * s.cholesky.matrixL().toDenseMatrix().diagonal().array().log().sum();
  const double n = static_cast<double>(data.inputs.rows());
  s.logLikelihood =
      -0.5 * residual.dot(s.alpha) - 0.5 * logDet - 0.5 * n * std::log(2.0 * std::numbers::pi);
  return s;
}

}  // namespace graintwin::calibrate
