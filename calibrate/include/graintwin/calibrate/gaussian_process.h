// Gaussian-process regression of one observable over the unit cube (Rasmussen and Williams,
// Gaussian Processes for Machine Learning, 2006, chapters 2 and 5):
//   y_i = m(x_i) + f(x_i) + e_i,  f ~ GP(0, Matern52),  e_i ~ N(0, noise_i + nugget)
// m is a constant or linear mean whose coefficients are estimated by generalised least squares
// (and whose uncertainty enters the predictive variance); noise_i is the known per-point noise
// (the run-to-run scatter squared); the nugget is optional and fitted. The outputs are
// standardised (centred, divided by their standard deviation) before fitting, so the
// hyperparameter bounds below are in units of the data's spread.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <optional>

#include "graintwin/calibrate/matern52.h"
#include "graintwin/calibrate/surrogate.h"

namespace graintwin::calibrate {

enum class MeanFunction { constant, linear };

struct GpOptions {
  MeanFunction mean = MeanFunction::constant;
  bool fitNugget = true;         // fit an extra homoscedastic noise variance
  double minLengthScale = 0.02;  // unit-cube units
  double maxLengthScale = 20.0;
  double minSignalVariance = 1e-3;  // standardised units (data variance = 1)
  double maxSignalVariance = 1e2;
  double minNugget = 1e-8;  // standardised units
  double maxNugget = 1.0;
  int starts = 8;  // deterministic multi-start of the likelihood maximisation
};

// The data a GP is conditioned on, standardised.
struct GpData {
  Eigen::MatrixXd inputs;   // n x d, unit cube
  Eigen::VectorXd outputs;  // n, standardised
  Eigen::VectorXd noise;    // n, known noise variances, standardised
  MeanFunction mean = MeanFunction::constant;
};

// Hyperparameters, standardised: ln l_1..ln l_d, ln s2, and ln nugget when it is fitted
// (a nugget that is not fitted is zero).
struct GpHyperparameters {
  Eigen::VectorXd lengthScales;  // unit-cube units
  double signalVariance = 1.0;   // standardised
  double nugget = 0.0;           // standardised
};

// The log marginal likelihood with the mean's coefficients profiled out (their GLS estimate),
// and, when `gradient` is given, its gradient with respect to
// (ln l_1..ln l_d, ln s2[, ln nugget]) (the nugget's entry only when withNuggetGradient).
double gpLogMarginalLikelihood(const GpData& data, const GpHyperparameters& hyper,
                               Eigen::VectorXd* gradient = nullptr,
                               bool withNuggetGradient = false);

class GaussianProcess : public Surrogate {
 public:
  // Fits the hyperparameters by maximising the marginal likelihood. `noiseVariance` (data
  // units^2, one per row, >= 0) is the known noise; all of x must lie in the unit cube.
  static GaussianProcess fit(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& outputs,
                             const Eigen::VectorXd& noiseVariance, const GpOptions& options = {});
  // Conditions on the data with the given (standardised) hyperparameters, no fitting.
  static GaussianProcess withHyperparameters(const Eigen::MatrixXd& inputs,
                                             const Eigen::VectorXd& outputs,
                                             const Eigen::VectorXd& noiseVariance,
                                             const GpHyperparameters& hyper, MeanFunction mean);

  Prediction predict(const Eigen::VectorXd& unit) const override;
  Eigen::VectorXd meanGradient(const Eigen::VectorXd& unit) const override;

  // The same GP (same hyperparameters and standardisation) also conditioned on (x, y) with
  // noise variance `noiseVariance` (data units^2): a fantasised observation.
  GaussianProcess conditionedOn(const Eigen::VectorXd& x, double y, double noiseVariance) const;

  // Leave-one-out residuals y_i - mu_{-i}(x_i) and their predictive variances (noise included),
  // data units, in closed form (R&W eq. 5.12, the mean's coefficients held fixed). For a GP
  // whose uncertainty is honest, residual^2 / variance averages about 1.
  struct LeaveOneOut {
    Eigen::VectorXd residuals;
    Eigen::VectorXd variances;
  };
  LeaveOneOut leaveOneOut() const;
  // The mean of residual^2 / variance over the leave-one-out predictions.
  double leaveOneOutMeanSquaredZ() const;

  const GpHyperparameters& hyperparameters() const { return hyper_; }
  double logMarginalLikelihood() const { return logLikelihood_; }
  // The fitted nugget and signal variance in the data's units^2.
  double nuggetVariance() const { return hyper_.nugget * scale_ * scale_; }
  double signalVariance() const { return hyper_.signalVariance * scale_ * scale_; }
  int size() const { return static_cast<int>(data_.inputs.rows()); }
  const Eigen::MatrixXd& inputs() const { return data_.inputs; }

 private:
  GaussianProcess(GpData data, GpHyperparameters hyper, double offset, double scale);

  GpData data_;
  GpHyperparameters hyper_;
  double offset_;  // data units: y = offset + scale * standardised
  double scale_;
  Matern52 kernel_;
  Eigen::MatrixXd pointsByColumn_;        // the inputs transposed, d x n
  Eigen::LLT<Eigen::MatrixXd> cholesky_;  // of K = s2 R + diag(noise) + nugget I (+ jitter)
  Eigen::VectorXd alpha_;                 // K^-1 (y - H beta)
  Eigen::VectorXd beta_;                  // mean coefficients (standardised)
  Eigen::MatrixXd kInvH_;                 // K^-1 H
  Eigen::LLT<Eigen::MatrixXd> gls_;       // of H^T K^-1 H
  double logLikelihood_ = 0.0;
};

}  // namespace graintwin::calibrate
