// The linear algebra a Gaussian process is conditioned with: the covariance matrix of the data,
// its Cholesky factor (with jitter when it is numerically singular), the mean's basis and the
// generalised-least-squares fit of its coefficients. Internal to calibrate.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "graintwin/calibrate/gaussian_process.h"

namespace graintwin::calibrate {

// The mean's basis at one point: (1) or (1, x - 0.5).
Eigen::VectorXd meanBasis(const Eigen::VectorXd& x, MeanFunction mean);
Eigen::MatrixXd meanBasisMatrix(const Eigen::MatrixXd& inputs, MeanFunction mean);

Matern52 kernelOf(const GpHyperparameters& hyper);

struct GpSolution {
  Eigen::LLT<Eigen::MatrixXd> cholesky;  // of K
  Eigen::MatrixXd basis;                 // H, n x p
  Eigen::MatrixXd kInvH;                 // K^-1 H
  Eigen::LLT<Eigen::MatrixXd> gls;       // of H^T K^-1 H
  Eigen::VectorXd beta;                  // GLS coefficients
  Eigen::VectorXd alpha;                 // K^-1 (y - H beta)
  double logLikelihood = 0.0;            // profiled log marginal likelihood
};

// K = s2 R + diag(noise) + nugget I; throws graintwin::Error if even 1e-4 s2 of jitter leaves
// it not positive definite.
Eigen::MatrixXd covarianceMatrix(const GpData& data, const GpHyperparameters& hyper);
GpSolution solveGp(const GpData& data, const GpHyperparameters& hyper);

}  // namespace graintwin::calibrate
