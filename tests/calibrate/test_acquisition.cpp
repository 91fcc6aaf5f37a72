#include <catch2/catch.hpp>
#include <cmath>

#include "graintwin/calibrate/acquisition.h"
#include "graintwin/calibrate/expected_improvement.h"
#include "graintwin/calibrate/objective.h"
#include "graintwin/calibrate/random.h"
#include "graintwin/calibrate/scatter.h"
#include "graintwin/calibrate/sobol.h"

using namespace graintwin::calibrate;

namespace {

// E[g(F)] for F ~ N(mean, sd^2) by Simpson's rule over mean +- 12 sd.
template <class G>
double gaussianExpectation(double mean, double sd, G g) {
  const int n = 20000;
  const double a = mean - 12 * sd, h = 24 * sd / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double x = a + i * h;
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * g(x) * standardNormalPdf((x - mean) / sd) / sd;
  }
  return sum * h / 3;
}

// A bowl with its minimum 0 at (0.3, 0.7): the misfit of a two-observable problem.
double bowl(const Eigen::VectorXd& u) {
  return 40 * std::pow(u[0] - 0.3, 2) + 25 * std::pow(u[1] - 0.7, 2) +
         10 * (u[0] - 0.3) * (u[1] - 0.7);
}

GaussianProcess logBowlGp(int n) {
  const Eigen::MatrixXd x = sobolDesign(2, n, 8);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) y[i] = std::log(bowl(x.row(i).transpose()) + 1.0);
  return GaussianProcess::fit(x, y, Eigen::VectorXd::Zero(n));
}

}  // namespace

TEST_CASE("Expected improvement in closed form equals numerical integration", "[calibrate]") {
  for (const auto& [mean, sd, best] : {std::tuple{1.0, 0.5, 0.8}, std::tuple{0.0, 2.0, 1.0},
                                       std::tuple{3.0, 0.3, 1.0}, std::tuple{-1.0, 1.0, 0.0}}) {
    const double numeric =
        gaussianExpectation(mean, sd, [&](double f) { return std::max(best - f, 0.0); });
    CHECK(expectedImprovement(mean, sd, best) == Approx(numeric).epsilon(1e-6).margin(1e-12));
  }
  CHECK(expectedImprovement(1.0, 0.0, 3.0) == 2.0);
  CHECK(expectedImprovement(3.0, 0.0, 1.0) == 0.0);
}

TEST_CASE("Log-normal expected improvement equals numerical integration", "[calibrate]") {
  for (const auto& [mean, sd, best, shift] :
       {std::tuple{0.5, 0.4, 1.0, 1.0}, std::tuple{2.0, 1.0, 3.0, 1.0},
        std::tuple{1.0, 0.2, 0.5, 0.5}, std::tuple{-0.5, 0.8, 0.2, 0.1}}) {
    const double numeric = gaussianExpectation(
        mean, sd, [&](double l) { return std::max(best - (std::exp(l) - shift), 0.0); });
    INFO("mean " << mean << " sd " << sd << " best " << best);
    CHECK(expectedImprovementLogNormal(mean, sd, best, shift) ==
          Approx(numeric).epsilon(1e-6).margin(1e-12));
  }
  CHECK(expectedImprovementLogNormal(0.0, 0.0, 2.0, 1.0) == Approx(2.0));  // 3 - e^0
  CHECK(expectedImprovementLogNormal(0.0, 1.0, -2.0, 1.0) == 0.0);         // best below -shift
}

TEST_CASE("The misfit and its scatter", "[calibrate]") {
  const std::vector<Target> targets{{"angle", 30.0, 0.3, 0.4}, {"flow", 2.0, 0.1, 0.0}};
  CHECK(misfit(targets, Eigen::Vector2d(31.0, 2.2)) == Approx(1.0 / 0.25 + 0.04 / 0.01));
  CHECK(misfitScatter(targets) == Approx(0.16 / 0.25));
}

TEST_CASE("A batch of proposals goes to the minimum, spreads out, and is deterministic",
          "[calibrate]") {
  const GaussianProcess gp = logBowlGp(16);
  const Eigen::MatrixXd none(0, 2);
  const std::vector<Proposal> batch = proposeBatch(gp, none, 4, 21);
  REQUIRE(batch.size() == 4);
  const Eigen::Vector2d minimum(0.3, 0.7);
  INFO("first proposal " << batch[0].unit.transpose());
  CHECK((batch[0].unit - minimum).norm() < 0.15);
  for (size_t a = 0; a < batch.size(); ++a)
    for (size_t b = a + 1; b < batch.size(); ++b)
      CHECK((batch[a].unit - batch[b].unit).norm() >= AcquisitionOptions{}.minimumSeparation);
  // The kriging believer: each pick sees the earlier ones, so the EI does not rise.
  for (size_t k = 1; k < batch.size(); ++k)
    CHECK(batch[k].expectedImprovement <= batch[k - 1].expectedImprovement * (1 + 1e-9));
  const std::vector<Proposal> again = proposeBatch(gp, none, 4, 21);
  for (size_t k = 0; k < batch.size(); ++k) CHECK(again[k].unit == batch[k].unit);
  // A point still running is not proposed again.
  Eigen::MatrixXd pending(1, 2);
  pending.row(0) = batch[0].unit.transpose();
  const std::vector<Proposal> afterPending = proposeBatch(gp, pending, 1, 21);
  CHECK((afterPending[0].unit - batch[0].unit).norm() >= AcquisitionOptions{}.minimumSeparation);
}

TEST_CASE("The expected gain left shrinks as the minimum is found", "[calibrate]") {
  const GaussianProcess coarse = logBowlGp(8);
  const GaussianProcess fine = logBowlGp(64);
  const double eiCoarse = proposeBatch(coarse, Eigen::MatrixXd(0, 2), 1, 3)[0].expectedImprovement;
  const double eiFine = proposeBatch(fine, Eigen::MatrixXd(0, 2), 1, 3)[0].expectedImprovement;
  INFO("EI left: 8 points " << eiCoarse << ", 64 points " << eiFine);
  CHECK(eiFine < 0.2 * eiCoarse);
  CHECK(expectedGainBelowScatter(0.05, 1.0, 0.1));
  CHECK_FALSE(expectedGainBelowScatter(0.2, 1.0, 0.1));
}

TEST_CASE("The pooled run-to-run scatter of replicate groups", "[calibrate]") {
  // Groups {1, 3} and {2, 4, 6}: squares 2 + 8 = 10 over 1 + 2 degrees of freedom.
  const ScatterEstimate small = pooledScatter({{1.0, 3.0}, {2.0, 4.0, 6.0}, {5.0}});
  CHECK(small.degreesOfFreedom == 3);
  CHECK(small.sd == Approx(std::sqrt(10.0 / 3.0)));
  CHECK(pooledScatter({{1.0}, {}}).degreesOfFreedom == 0);
  CHECK(pooledScatter({{1.0}}).sd == 0.0);
  // Draws of sd 0.5 around different means: the pooled sd recovers 0.5.
  Rng rng(12);
  std::vector<std::vector<double>> groups(200);
  for (size_t g = 0; g < groups.size(); ++g)
    for (int k = 0; k < 3; ++k) groups[g].push_back(static_cast<double>(g) + 0.5 * rng.normal());
  CHECK(pooledScatter(groups).sd == Approx(0.5).epsilon(0.05));  // 400 dof: sd error ~3.5 %
}
