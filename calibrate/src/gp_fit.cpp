// GaussianProcess::fit: hyperparameters by maximising the marginal likelihood with L-BFGS from
// deterministic starts. Each bounded log-hyperparameter t in [lo, hi] is optimised through
// t = lo + (hi - lo) sigmoid(u), u unbounded, so the bounds hold without a constrained solver.
#include <cmath>
#include <limits>

#include "graintwin/calibrate/gaussian_process.h"
#include "graintwin/calibrate/sobol.h"
#include "graintwin/core/error.h"
#include "lbfgs.h"

namespace graintwin::calibrate {
namespace {

struct LogBounds {
  Eigen::VectorXd lo, hi;  // of (ln l_1..ln l_d, ln s2[, ln nugget])
};

LogBounds boundsOf(int d, const GpOptions& o) {
  const int m = d + 1 + (o.fitNugget ? 1 : 0);
  LogBounds b{Eigen::VectorXd(m), Eigen::VectorXd(m)};
  b.lo.head(d).setConstant(std::log(o.minLengthScale));
  b.hi.head(d).setConstant(std::log(o.maxLengthScale));
  b.lo[d] = std::log(o.minSignalVariance);
  b.hi[d] = std::log(o.maxSignalVariance);
  if (o.fitNugget) b.lo[d + 1] = std::log(o.minNugget), b.hi[d + 1] = std::log(o.maxNugget);
  return b;
}

double sigmoid(double u) {
  return 1.0 / (1.0 + std::exp(-u));
}

GpHyperparameters hyperOf(const Eigen::VectorXd& logTheta, int d, bool withNugget) {
  GpHyperparameters h;
  h.lengthScales = logTheta.head(d).array().exp();
  h.signalVariance = std::exp(logTheta[d]);
  h.nugget = withNugget ? std::exp(logTheta[d + 1]) : 0.0;
  return h;
}

// The deterministic starts, as fractions of each bound's log range: a sensible middle
// (lengths a third of the cube, the data's variance, a small nugget), then unscrambled Sobol'
// points over the central 80 % of the box.
std::vector<Eigen::VectorXd> startFractions(int m, int d, int count, const LogBounds& b) {
  std::vector<Eigen::VectorXd> starts;
  Eigen::VectorXd middle(m);
  middle.head(d).setConstant(std::log(0.3));
  middle[d] = 0.0;
  if (m > d + 1) middle[d + 1] = std::log(1e-3);
  starts.push_back(
      ((middle - b.lo).array() / (b.hi - b.lo).array()).cwiseMax(0.05).cwiseMin(0.95).matrix());
  const SobolSequence sobol(std::min(m, SobolSequence::maxDimension));
  for (int k = 1; static_cast<int>(starts.size()) < count; ++k) {
    Eigen::VectorXd f = Eigen::VectorXd::Constant(m, 0.5);
    f.head(sobol.dimension()) = 0.1 + 0.8 * sobol.point(static_cast<std::uint32_t>(k)).array();
    starts.push_back(f);
  }
  return starts;
}

}  // namespace

GaussianProcess GaussianProcess::fit(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& outputs,
                                     const Eigen::VectorXd& noiseVariance,
                                     const GpOptions& options) {
  GT_ASSERT(inputs.rows() == outputs.size() && noiseVariance.size() == outputs.size());
  GT_ASSERT(options.starts >= 1);
  const int d = static_cast<int>(inputs.cols());
  // Standardise once; withHyperparameters repeats the same arithmetic.
  const GaussianProcess probe = withHyperparameters(
      inputs, outputs, noiseVariance,
      GpHyperparameters{Eigen::VectorXd::Constant(d, 0.3), 1.0, options.fitNugget ? 1e-3 : 0.0},
      options.mean);
  const GpData& data = probe.data_;
  const LogBounds b = boundsOf(d, options);
  const Eigen::VectorXd range = b.hi - b.lo;

  auto negativeLikelihood = [&](const Eigen::VectorXd& u, Eigen::VectorXd& gradient) {
    const Eigen::VectorXd s = u.unaryExpr(&sigmoid);
    const Eigen::VectorXd logTheta = b.lo.array() + range.array() * s.array();
    Eigen::VectorXd g;
    double value;
    try {
      value = -gpLogMarginalLikelihood(data, hyperOf(logTheta, d, options.fitNugget), &g,
                                       options.fitNugget);
    } catch (const Error&) {
      return std::numeric_limits<double>::infinity();
    }
    gradient = -(g.array() * range.array() * s.array() * (1.0 - s.array())).matrix();
    return value;
  };

  double bestValue = std::numeric_limits<double>::infinity();
  Eigen::VectorXd bestLogTheta = b.lo + 0.5 * range;
  for (const Eigen::VectorXd& f :
       startFractions(static_cast<int>(b.lo.size()), d, options.starts, b)) {
    const Eigen::VectorXd u0 = (f.array() / (1.0 - f.array())).log();
    const LbfgsResult r = minimiseLbfgs(negativeLikelihood, u0);
    if (r.value < bestValue) {
      bestValue = r.value;
      bestLogTheta = b.lo.array() + range.array() * r.x.unaryExpr(&sigmoid).array();
    }
  }
  GaussianProcess gp(data, hyperOf(bestLogTheta, d, options.fitNugget), probe.offset_,
                     probe.scale_);
  return gp;
}

}  // namespace graintwin::calibrate
