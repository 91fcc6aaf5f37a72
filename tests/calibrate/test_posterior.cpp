#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "analytic_surrogate.h"
#include "graintwin/calibrate/posterior.h"

using namespace graintwin::calibrate;
using graintwin::calibrate::testing::AnalyticSurrogate;

TEST_CASE("The posterior of a linear-Gaussian problem matches the analytic one", "[calibrate]") {
  // mu = A u, Gaussian errors: the posterior is N(u*, (A^T W A)^-1) (far from the cube's faces).
  Eigen::Matrix2d a;
  a << 2.0, 1.0, 1.0, -1.0;
  const Eigen::Vector2d truth(0.4, 0.6);
  const Eigen::Vector2d y = a * truth;
  const AnalyticSurrogate first([&](const Eigen::VectorXd& u) { return a.row(0).dot(u); });
  const AnalyticSurrogate second([&](const Eigen::VectorXd& u) { return a.row(1).dot(u); });
  // sigma^2 = 0.012^2 + 0.016^2 = 0.02^2 for the first, 0.03^2 for the second.
  const std::vector<Target> targets{{"y1", y[0], 0.012, 0.016}, {"y2", y[1], 0.03, 0.0}};
  const ParameterSpace space({{"p", 0.0, 1.0, Scale::linear}, {"q", 0.0, 1.0, Scale::linear}});
  const Posterior post = samplePosterior(space, {&first, &second}, targets, 5);

  const Eigen::Matrix2d w = Eigen::Vector2d(1 / 0.0004, 1 / 0.0009).asDiagonal();
  const Eigen::Matrix2d covariance = (a.transpose() * w * a).inverse();
  const Eigen::Vector2d sd = covariance.diagonal().cwiseSqrt();
  const double rho = covariance(0, 1) / (sd[0] * sd[1]);
  INFO("analytic sd " << sd.transpose() << ", rho " << rho << "; sampled sd "
                      << post.covarianceUnit.diagonal().cwiseSqrt().transpose() << ", rho "
                      << post.correlation(0, 1) << ", acceptance " << post.acceptanceRate);
  for (int j = 0; j < 2; ++j) {
    CHECK(std::abs(post.meanUnit[j] - truth[j]) < 0.08 * sd[j]);
    CHECK(std::abs(post.medianUnit[j] - truth[j]) < 0.08 * sd[j]);
    CHECK(std::sqrt(post.covarianceUnit(j, j)) == Approx(sd[j]).epsilon(0.06));
    // The 95 % interval: truth +- 1.96 sd.
    CHECK(post.parameters[static_cast<size_t>(j)].lo95 ==
          Approx(truth[j] - 1.96 * sd[j]).margin(0.12 * sd[j]));
    CHECK(post.parameters[static_cast<size_t>(j)].hi95 ==
          Approx(truth[j] + 1.96 * sd[j]).margin(0.12 * sd[j]));
    CHECK(std::abs(post.modeUnit[j] - truth[j]) < 0.3 * sd[j]);
  }
  CHECK(post.correlation(0, 1) == Approx(rho).margin(0.04));
  CHECK(post.acceptanceRate > 0.2);
  // Seeded: the same seed gives the same draws.
  const Posterior again = samplePosterior(space, {&first, &second}, targets, 5);
  CHECK(again.samplesUnit == post.samplesUnit);
}

TEST_CASE("The surrogate's own variance widens the posterior", "[calibrate]") {
  class Unsure : public AnalyticSurrogate {
   public:
    Unsure() : AnalyticSurrogate([](const Eigen::VectorXd& u) { return u[0]; }) {}
    Prediction predict(const Eigen::VectorXd& u) const override { return {u[0], 0.03 * 0.03}; }
  };
  const AnalyticSurrogate sure([](const Eigen::VectorXd& u) { return u[0]; });
  const Unsure unsure;
  const std::vector<Target> targets{{"y", 0.5, 0.04, 0.0}};
  const ParameterSpace space({{"p", 0.0, 1.0, Scale::linear}});
  const double sdSure = std::sqrt(samplePosterior(space, {&sure}, targets, 1).covarianceUnit(0, 0));
  const double sdUnsure =
      std::sqrt(samplePosterior(space, {&unsure}, targets, 1).covarianceUnit(0, 0));
  CHECK(sdSure == Approx(0.04).epsilon(0.06));
  CHECK(sdUnsure == Approx(0.05).epsilon(0.06));  // sqrt(0.04^2 + 0.03^2)
}

TEST_CASE("Posterior intervals of a log-scale parameter are in its own unit", "[calibrate]") {
  const ParameterSpace space({{"c", 10.0, 1000.0, Scale::log}});
  Eigen::MatrixXd samples(5, 1);
  samples << 0.1, 0.3, 0.5, 0.7, 0.9;
  const Posterior post = summarisePosterior(space, samples, Eigen::VectorXd::Constant(1, 0.5));
  CHECK(post.parameters[0].median == Approx(100.0));
  CHECK(post.parameters[0].mode == Approx(100.0));
  // The 2.5 % quantile of the five draws: 0.1 + 0.1 * 0.2 = 0.12 in the cube.
  CHECK(post.parameters[0].lo95 == Approx(10.0 * std::pow(100.0, 0.12)));
  CHECK(post.parameters[0].hi95 == Approx(10.0 * std::pow(100.0, 0.88)));
}

TEST_CASE("Targets sharing a surrogate share its error in the likelihood", "[calibrate]") {
  // Two recordings y1, y2 of one observable with surrogate N(mu, c): jointly Gaussian with
  // covariance diag(s1^2, s2^2) + c 1 1^T, written out here with a 2 x 2 inverse.
  class Unsure : public AnalyticSurrogate {
   public:
    Unsure() : AnalyticSurrogate([](const Eigen::VectorXd& u) { return 2.0 * u[0]; }) {}
    Prediction predict(const Eigen::VectorXd& u) const override { return {2.0 * u[0], 0.09}; }
  };
  const Unsure shared, other;
  const std::vector<Target> targets{{"y1", 1.1, 0.1, 0.2}, {"y2", 0.8, 0.3, 0.2}};
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.45);
  Eigen::Matrix2d covariance;
  covariance << 0.05 + 0.09, 0.09, 0.09, 0.13 + 0.09;
  const Eigen::Vector2d r(1.1 - 0.9, 0.8 - 0.9);
  const double expected = -0.5 * r.dot(covariance.inverse() * r) -
                          0.5 * std::log(covariance.determinant()) - std::log(2 * M_PI);
  CHECK(logLikelihood({&shared, &shared}, targets, u) == Approx(expected).epsilon(1e-12));
  // Two different surrogates with the same predictions: independent errors.
  const double independent = -0.5 * (r[0] * r[0] / 0.14 + r[1] * r[1] / 0.22) -
                             0.5 * std::log(0.14 * 0.22) - std::log(2 * M_PI);
  CHECK(logLikelihood({&shared, &other}, targets, u) == Approx(independent).epsilon(1e-12));
}

TEST_CASE("A scatter estimated from three seeds widens the intervals to their 95 % coverage",
          "[calibrate][coverage]") {
  // y = u, the truth u = 0.5; the recording is the truth plus the run-to-run scatter (sd 0.03),
  // and the campaign knows that scatter only from three seeds (2 dof). Taken as known, the 95 %
  // interval y +- 1.96 s covers the truth with probability P(|t_2| < 1.96) = 0.81; widened by
  // posteriorVariance, P(|t_2| < 4.30) = 0.95.
  const AnalyticSurrogate identity([](const Eigen::VectorXd& u) { return u[0]; });
  const ParameterSpace space({{"p", 0.0, 1.0, Scale::linear}});
  std::mt19937_64 rng(7);
  std::normal_distribution<double> scatter(0.0, 0.03);
  const int trials = 160;
  int covered_known = 0, covered_widened = 0;
  SamplerOptions quick;
  quick.burnIn = 200;
  quick.steps = 600;
  for (int k = 0; k < trials; ++k) {
    const double y = 0.5 + scatter(rng);
    const double a = scatter(rng), b = scatter(rng), c = scatter(rng);
    const double m = (a + b + c) / 3;
    const double s = std::sqrt(((a - m) * (a - m) + (b - m) * (b - m) + (c - m) * (c - m)) / 2);
    Target t{"y", y, 0.0, s};
    auto covers = [&](const Target& target) {
      const Posterior post = samplePosterior(space, {&identity}, {target}, 11 + k, quick);
      return post.parameters[0].lo95 <= 0.5 && 0.5 <= post.parameters[0].hi95;
    };
    covered_known += covers(t);
    t.scatterDegreesOfFreedom = 2;
    CHECK(posteriorVariance(t) == Approx(s * s * std::pow(4.302653 / 1.959964, 2)));
    covered_widened += covers(t);
  }
  const double known = double(covered_known) / trials, widened = double(covered_widened) / trials;
  INFO("coverage: scatter taken as known " << known << ", widened " << widened);
  // Binomial standard errors over 160 trials: 0.031 at 0.81, 0.017 at 0.95.
  CHECK(known == Approx(0.81).margin(0.08));
  CHECK(widened == Approx(0.95).margin(0.045));
}
