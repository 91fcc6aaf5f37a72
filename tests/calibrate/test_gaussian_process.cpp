#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "graintwin/calibrate/gaussian_process.h"
#include "graintwin/calibrate/random.h"
#include "graintwin/calibrate/sobol.h"

using namespace graintwin::calibrate;

namespace {

double testFunction(const Eigen::VectorXd& x) {
  return std::sin(3.0 * x[0]) + x[1] * x[1];
}

Eigen::VectorXd valuesOf(const Eigen::MatrixXd& x) {
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) y[i] = testFunction(x.row(i).transpose());
  return y;
}

// A draw of a zero-mean GP with the given kernel at the rows of x, plus white noise.
Eigen::VectorXd gpDraw(const Eigen::MatrixXd& x, const Matern52& kernel, double noise, Rng& rng) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b)
      k(a, b) = kernel(x.row(a).transpose(), x.row(b).transpose()) + (a == b ? noise + 1e-10 : 0.0);
  const Eigen::MatrixXd l = k.llt().matrixL();
  Eigen::VectorXd z(n);
  for (Eigen::Index i = 0; i < n; ++i) z[i] = rng.normal();
  return l * z;
}

GpData dataFor(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double noise,
               MeanFunction mean) {
  return GpData{x, y, Eigen::VectorXd::Constant(y.size(), noise), mean};
}

}  // namespace

TEST_CASE("Matern 5/2 kernel: values and gradients against finite differences", "[calibrate]") {
  const Matern52 k{Eigen::Vector2d(0.3, 0.7), 2.0};
  const Eigen::Vector2d a(0.2, 0.9), b(0.5, 0.4);
  const double r = std::sqrt(std::pow(0.3 / 0.3, 2) + std::pow(0.5 / 0.7, 2));
  CHECK(k(a, b) ==
        Approx(2.0 * (1 + std::sqrt(5.0) * r + 5.0 / 3.0 * r * r) * std::exp(-std::sqrt(5.0) * r)));
  CHECK(k(a, a) == Approx(2.0));
  const Eigen::VectorXd gl = k.gradientLogLengthScales(a, b);
  const Eigen::VectorXd gx = k.gradientFirst(a, b);
  for (int j = 0; j < 2; ++j) {
    const double h = 1e-6;
    Matern52 up = k, down = k;
    up.lengthScales[j] *= std::exp(h);
    down.lengthScales[j] *= std::exp(-h);
    CHECK(gl[j] == Approx((up(a, b) - down(a, b)) / (2 * h)).epsilon(1e-6));
    Eigen::VectorXd ap = a, am = a;
    ap[j] += h;
    am[j] -= h;
    CHECK(gx[j] == Approx((k(ap, b) - k(am, b)) / (2 * h)).epsilon(1e-6));
  }
  CHECK(k.gradientFirst(a, a).norm() == 0.0);
  // The vectorised forms against the scalar ones.
  Eigen::MatrixXd points(2, 3);
  points << 0.5, 0.2, 0.9, 0.4, 0.9, 0.1;
  const Eigen::Vector3d weights(0.7, -1.2, 2.0);
  const Eigen::VectorXd cross = k.crossCovariance(points, a);
  Eigen::VectorXd weighted = Eigen::VectorXd::Zero(2);
  for (int i = 0; i < 3; ++i) {
    CHECK(cross[i] == Approx(k(a, points.col(i))).epsilon(1e-14));
    weighted += weights[i] * k.gradientFirst(a, points.col(i));
  }
  const Eigen::VectorXd vectorised = k.weightedGradient(points, a, weights);
  for (int j = 0; j < 2; ++j) CHECK(vectorised[j] == Approx(weighted[j]).epsilon(1e-12));
}

TEST_CASE("GP log marginal likelihood equals a direct dense computation", "[calibrate]") {
  const Eigen::MatrixXd x = sobolDesign(2, 12, 3);
  const Eigen::VectorXd y = valuesOf(x);
  const GpHyperparameters hyper{Eigen::Vector2d(0.4, 0.6), 1.3, 0.01};
  const double noise = 0.02;
  const GpData data = dataFor(x, y, noise, MeanFunction::constant);
  // Independent: K by its definition, inverse and determinant by LU, beta by GLS.
  const Matern52 kernel{hyper.lengthScales, hyper.signalVariance};
  Eigen::MatrixXd k(12, 12);
  for (int a = 0; a < 12; ++a)
    for (int b = 0; b < 12; ++b)
      k(a, b) = kernel(x.row(a).transpose(), x.row(b).transpose()) +
                (a == b ? noise + hyper.nugget : 0.0);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(k);
  const Eigen::MatrixXd inverse = lu.inverse();
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(12);
  const double beta = ones.dot(inverse * y) / ones.dot(inverse * ones);
  const Eigen::VectorXd r = y - beta * ones;
  const double expected = -0.5 * r.dot(inverse * r) - 0.5 * std::log(lu.determinant()) -
                          6.0 * std::log(2.0 * std::numbers::pi);
  CHECK(gpLogMarginalLikelihood(data, hyper) == Approx(expected).epsilon(1e-10));
}

TEST_CASE("GP log marginal likelihood gradient matches finite differences", "[calibrate]") {
  const Eigen::MatrixXd x = sobolDesign(3, 15, 11);
  Eigen::VectorXd y(15);
  for (int i = 0; i < 15; ++i) y[i] = std::cos(4 * x(i, 0)) + x(i, 1) - 0.5 * x(i, 2) * x(i, 0);
  for (const MeanFunction mean : {MeanFunction::constant, MeanFunction::linear}) {
    const GpData data = dataFor(x, y, 0.003, mean);
    const GpHyperparameters hyper{Eigen::Vector3d(0.3, 0.9, 0.5), 0.8, 0.02};
    Eigen::VectorXd gradient;
    gpLogMarginalLikelihood(data, hyper, &gradient, true);
    REQUIRE(gradient.size() == 5);
    for (int k = 0; k < 5; ++k) {
      auto shifted = [&](double h) {
        GpHyperparameters p = hyper;
        if (k < 3) p.lengthScales[k] *= std::exp(h);
        if (k == 3) p.signalVariance *= std::exp(h);
        if (k == 4) p.nugget *= std::exp(h);
        return gpLogMarginalLikelihood(data, p);
      };
      const double h = 1e-5;
      INFO("mean " << static_cast<int>(mean) << ", hyperparameter " << k);
      CHECK(gradient[k] == Approx((shifted(h) - shifted(-h)) / (2 * h)).epsilon(1e-5).margin(1e-7));
    }
  }
}

TEST_CASE("A noise-free GP interpolates a known function; its variance vanishes at the data",
          "[calibrate]") {
  const Eigen::MatrixXd x = sobolDesign(2, 32, 1);
  const Eigen::VectorXd y = valuesOf(x);
  GpOptions options;
  options.fitNugget = false;
  const GaussianProcess gp = GaussianProcess::fit(x, y, Eigen::VectorXd::Zero(32), options);
  double varianceAtData = 0.0;
  for (int i = 0; i < 32; ++i) {
    const Prediction p = gp.predict(x.row(i).transpose());
    CHECK(p.mean == Approx(y[i]).margin(1e-5));
    CHECK(p.variance < 1e-6 * gp.signalVariance());
    varianceAtData = std::max(varianceAtData, p.variance);
  }
  const Eigen::MatrixXd test = sobolDesign(2, 200, 99);
  double squaredError = 0.0, varianceAway = 0.0;
  for (int i = 0; i < 200; ++i) {
    const Prediction p = gp.predict(test.row(i).transpose());
    squaredError += std::pow(p.mean - testFunction(test.row(i).transpose()), 2) / 200;
    varianceAway += p.variance / 200;
  }
  INFO("RMS error " << std::sqrt(squaredError) << ", mean variance " << varianceAway
                    << ", largest at the data " << varianceAtData);
  CHECK(std::sqrt(squaredError) < 0.02);  // the function spans about 2
  CHECK(varianceAway > 100 * varianceAtData);
  // The predictive sd is an honest error bar: most errors are within 2 sd.
  int within = 0;
  for (int i = 0; i < 200; ++i) {
    const Prediction p = gp.predict(test.row(i).transpose());
    within += std::abs(p.mean - testFunction(test.row(i).transpose())) < 2 * std::sqrt(p.variance);
  }
  CHECK(within > 150);
}

TEST_CASE("GP mean gradient matches finite differences of its mean", "[calibrate]") {
  const Eigen::MatrixXd x = sobolDesign(2, 20, 4);
  const Eigen::VectorXd y = valuesOf(x);
  for (const MeanFunction mean : {MeanFunction::constant, MeanFunction::linear}) {
    GpOptions options;
    options.mean = mean;
    const GaussianProcess gp =
        GaussianProcess::fit(x, y, Eigen::VectorXd::Constant(20, 1e-4), options);
    const Eigen::Vector2d at(0.37, 0.61);
    const Eigen::VectorXd g = gp.meanGradient(at);
    for (int j = 0; j < 2; ++j) {
      Eigen::VectorXd a = at, b = at;
      a[j] += 1e-6;
      b[j] -= 1e-6;
      CHECK(g[j] == Approx((gp.predict(a).mean - gp.predict(b).mean) / 2e-6).epsilon(1e-5));
    }
    // And it approximates the true gradient (3 cos(3 x0), 2 x1).
    CHECK(g[0] == Approx(3 * std::cos(3 * 0.37)).margin(0.1));
    CHECK(g[1] == Approx(2 * 0.61).margin(0.1));
  }
}

TEST_CASE("GP predictions (and a fantasised point) equal an independent kriging computation",
          "[calibrate]") {
  const Eigen::MatrixXd x = sobolDesign(2, 10, 2);
  const Eigen::VectorXd y = valuesOf(x);
  const GaussianProcess gp = GaussianProcess::fit(x, y, Eigen::VectorXd::Constant(10, 1e-3));
  const Eigen::Vector2d extra(0.3, 0.3);
  const GaussianProcess fantasy = gp.conditionedOn(extra, 0.7, 2e-3);
  REQUIRE(fantasy.size() == 11);
  // Universal kriging with a constant mean in the data's units, written out.
  Eigen::MatrixXd xs(11, 2);
  xs << x, extra.transpose();
  Eigen::VectorXd ys(11), noise(11);
  ys << y, 0.7;
  noise << Eigen::VectorXd::Constant(10, 1e-3), 2e-3;
  const Matern52 kernel{gp.hyperparameters().lengthScales, gp.signalVariance()};
  Eigen::MatrixXd k(11, 11);
  for (int a = 0; a < 11; ++a)
    for (int b = 0; b < 11; ++b)
      k(a, b) = kernel(xs.row(a).transpose(), xs.row(b).transpose()) +
                (a == b ? noise[a] + gp.nuggetVariance() : 0.0);
  const Eigen::MatrixXd inverse = k.inverse();
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(11);
  const double beta = ones.dot(inverse * ys) / ones.dot(inverse * ones);
  for (const Eigen::Vector2d& at : {Eigen::Vector2d(0.3, 0.3), Eigen::Vector2d(0.8, 0.1)}) {
    Eigen::VectorXd kStar(11);
    for (int i = 0; i < 11; ++i) kStar[i] = kernel(at, xs.row(i).transpose());
    const double mean = beta + kStar.dot(inverse * (ys - beta * ones));
    const double u = 1.0 - ones.dot(inverse * kStar);
    const double variance =
        gp.signalVariance() - kStar.dot(inverse * kStar) + u * u / ones.dot(inverse * ones);
    const Prediction p = fantasy.predict(at);
    CHECK(p.mean == Approx(mean).epsilon(1e-8));
    CHECK(p.variance == Approx(variance).epsilon(1e-6));
  }
  CHECK(fantasy.predict(extra).variance < gp.predict(extra).variance);
}

TEST_CASE("GP hyperparameters recover the length scales of GP draws", "[calibrate]") {
  const Matern52 truth{Eigen::Vector2d(0.15, 0.6), 1.0};
  const double noise = 1e-4;
  const Eigen::MatrixXd x = sobolDesign(2, 64, 17);
  double logError0 = 0.0, logError1 = 0.0;
  const int seeds = 5;
  GpOptions options;
  options.fitNugget = false;
  for (int s = 0; s < seeds; ++s) {
    Rng rng(static_cast<std::uint64_t>(1000 + s));
    const Eigen::VectorXd y = gpDraw(x, truth, noise, rng);
    const GaussianProcess gp =
        GaussianProcess::fit(x, y, Eigen::VectorXd::Constant(64, noise), options);
    // Fitted on standardised data: lengths are scale-free.
    const Eigen::VectorXd l = gp.hyperparameters().lengthScales;
    INFO("seed " << s << ": lengths " << l.transpose());
    CHECK(l[0] < l[1]);
    CHECK(std::abs(std::log(l[0] / 0.15)) < std::log(1.6));
    logError0 += std::abs(std::log(l[0] / 0.15)) / seeds;
    logError1 += std::abs(std::log(l[1] / 0.6)) / seeds;
  }
  INFO("mean |ln(l/l_true)|: " << logError0 << ", " << logError1);
  CHECK(logError0 < 0.25);
  CHECK(logError1 < 0.4);
}

TEST_CASE("GP leave-one-out residuals equal refits without each point; honest on GP draws",
          "[calibrate]") {
  const Eigen::MatrixXd x = sobolDesign(2, 12, 6);
  const Eigen::VectorXd y = valuesOf(x);
  const double noise = 4e-3;
  const GaussianProcess gp = GaussianProcess::fit(x, y, Eigen::VectorXd::Constant(12, noise));
  const GaussianProcess::LeaveOneOut loo = gp.leaveOneOut();
  // Independent: simple kriging on the other 11 points, the mean held at the full fit's
  // constant (the prediction far away, where every covariance has vanished).
  const double mean = gp.predict(Eigen::Vector2d(1e3, 1e3)).mean;
  const Matern52 kernel{gp.hyperparameters().lengthScales, gp.signalVariance()};
  const double diagonalNoise = noise + gp.nuggetVariance();
  for (int i = 0; i < 12; ++i) {
    Eigen::MatrixXd k(11, 11);
    Eigen::VectorXd kStar(11), rest(11);
    for (int a = 0, ra = 0; a < 12; ++a) {
      if (a == i) continue;
      kStar[ra] = kernel(x.row(i).transpose(), x.row(a).transpose());
      rest[ra] = y[a] - mean;
      for (int b = 0, rb = 0; b < 12; ++b) {
        if (b == i) continue;
        k(ra, rb) =
            kernel(x.row(a).transpose(), x.row(b).transpose()) + (a == b ? diagonalNoise : 0.0);
        ++rb;
      }
      ++ra;
    }
    const Eigen::MatrixXd inverse = k.inverse();
    CHECK(loo.residuals[i] == Approx(y[i] - mean - kStar.dot(inverse * rest)).epsilon(1e-6));
    CHECK(loo.variances[i] ==
          Approx(gp.signalVariance() + diagonalNoise - kStar.dot(inverse * kStar)).epsilon(1e-6));
  }
  // On draws from a GP with the fitted model's family, z^2 averages about 1.
  const Matern52 truth{Eigen::Vector2d(0.3, 0.5), 1.0};
  double meanZ2 = 0.0;
  for (int s = 0; s < 4; ++s) {
    Rng rng(static_cast<std::uint64_t>(50 + s));
    const Eigen::MatrixXd points = sobolDesign(2, 48, static_cast<std::uint64_t>(s));
    const Eigen::VectorXd draw = gpDraw(points, truth, 1e-3, rng);
    meanZ2 += GaussianProcess::fit(points, draw, Eigen::VectorXd::Constant(48, 1e-3))
                  .leaveOneOutMeanSquaredZ() /
              4;
  }
  CHECK(meanZ2 == Approx(1.0).margin(0.3));
}
