#include "graintwin/calibrate/acquisition.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "graintwin/calibrate/expected_improvement.h"
#include "graintwin/calibrate/random.h"
#include "graintwin/calibrate/sobol.h"
#include "graintwin/core/error.h"
#include "nelder_mead.h"

namespace graintwin::calibrate {
namespace {

struct Candidate {
  Eigen::VectorXd unit;
  double ei;
};

// The evaluated points in increasing order of the GP mean.
std::vector<Eigen::Index> inputsByMean(const GaussianProcess& gp) {
  std::vector<double> means(static_cast<size_t>(gp.size()));
  for (int i = 0; i < gp.size(); ++i)
    means[static_cast<size_t>(i)] = gp.predict(gp.inputs().row(i).transpose()).mean;
  std::vector<Eigen::Index> order(means.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) {
    return means[static_cast<size_t>(a)] < means[static_cast<size_t>(b)];
  });
  return order;
}

// EI, zero within the minimum separation of a point the GP holds.
double separatedEi(const GaussianProcess& gp, const Eigen::VectorXd& u, double best,
                   const AcquisitionOptions& o) {
  const double r2 = o.minimumSeparation * o.minimumSeparation;
  for (int i = 0; i < gp.size(); ++i)
    if ((gp.inputs().row(i).transpose() - u).squaredNorm() < r2) return 0.0;
  return misfitExpectedImprovement(gp, u, best, o.shift);
}

std::vector<Candidate> candidatesFor(const GaussianProcess& gp, double best, std::uint64_t seed,
                                     const AcquisitionOptions& o) {
  const int d = static_cast<int>(gp.inputs().cols());
  std::vector<Candidate> out;
  const Eigen::MatrixXd sobol = SobolSequence(d, seed).points(0, o.candidates);
  for (Eigen::Index i = 0; i < sobol.rows(); ++i) out.push_back({sobol.row(i).transpose(), 0.0});
  Rng rng(deriveSeed(seed, 0xACC));
  const std::vector<Eigen::Index> order = inputsByMean(gp);
  const size_t centres = std::min<size_t>(order.size(), 4);
  for (int k = 0; centres > 0 && k < o.localCandidates; ++k) {
    Eigen::VectorXd x = gp.inputs().row(order[static_cast<size_t>(k) % centres]).transpose();
    for (int j = 0; j < d; ++j) x[j] += o.localJitter * rng.normal();
    out.push_back({x.cwiseMax(0.0).cwiseMin(1.0), 0.0});
  }
  for (Candidate& c : out) c.ei = separatedEi(gp, c.unit, best, o);
  return out;
}

Proposal bestProposal(const GaussianProcess& gp, std::uint64_t seed, const AcquisitionOptions& o) {
  const double best = incumbentMisfit(gp, o.shift);
  std::vector<Candidate> candidates = candidatesFor(gp, best, seed, o);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.ei > b.ei; });
  auto negativeLogEi = [&](const Eigen::VectorXd& u) {
    return -std::log(separatedEi(gp, u, best, o) + 1e-300);
  };
  Proposal result{candidates.front().unit, candidates.front().ei};
  const size_t starts = std::min<size_t>(candidates.size(), static_cast<size_t>(o.polishStarts));
  for (size_t s = 0; s < starts; ++s) {
    const NelderMeadResult r =
        minimiseNelderMeadInCube(negativeLogEi, candidates[s].unit, 0.02, o.polishEvaluations);
    const double ei = separatedEi(gp, r.x, best, o);
    if (ei > result.expectedImprovement) result = {r.x, ei};
  }
  return result;
}

double fantasyNoise(const GaussianProcess& gp) {
  return std::max(gp.nuggetVariance(), 1e-8 * gp.signalVariance());
}

}  // namespace

double incumbentMisfit(const GaussianProcess& logMisfit, double shift) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < logMisfit.size(); ++i)
    best = std::min(best, logMisfit.predict(logMisfit.inputs().row(i).transpose()).mean);
  return std::exp(best) - shift;
}

double misfitExpectedImprovement(const GaussianProcess& logMisfit, const Eigen::VectorXd& unit,
                                 double best, double shift) {
  const Prediction p = logMisfit.predict(unit);
  return expectedImprovementLogNormal(p.mean, std::sqrt(p.variance), best, shift);
}

std::vector<Proposal> proposeBatch(const GaussianProcess& logMisfit, const Eigen::MatrixXd& pending,
                                   int count, std::uint64_t seed,
                                   const AcquisitionOptions& options) {
  GT_ASSERT(count >= 0 && options.candidates >= 1);
  GaussianProcess believer = logMisfit;
  const double noise = fantasyNoise(logMisfit);
  auto believe = [&](const Eigen::VectorXd& x) {
    believer = believer.conditionedOn(x, believer.predict(x).mean, noise);
  };
  for (Eigen::Index i = 0; i < pending.rows(); ++i) believe(pending.row(i).transpose());
  std::vector<Proposal> batch;
  for (int k = 0; k < count; ++k) {
    batch.push_back(
        bestProposal(believer, deriveSeed(seed, static_cast<std::uint64_t>(k)), options));
    believe(batch.back().unit);
  }
  return batch;
}

bool expectedGainBelowScatter(double expectedImprovement, double misfitScatter, double fraction) {
  return expectedImprovement < fraction * misfitScatter;
}

}  // namespace graintwin::calibrate
