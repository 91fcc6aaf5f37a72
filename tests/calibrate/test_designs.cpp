#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "graintwin/calibrate/latin_hypercube.h"
#include "graintwin/calibrate/random.h"
#include "graintwin/calibrate/sobol.h"

using namespace graintwin::calibrate;

namespace {

// Counts of points in each of the 2^a x 2^b elementary boxes of axes (i, j).
std::vector<int> boxCounts(const Eigen::MatrixXd& p, int i, int j, int a, int b) {
  std::vector<int> counts(static_cast<size_t>(1 << (a + b)), 0);
  for (Eigen::Index r = 0; r < p.rows(); ++r) {
    const int x = static_cast<int>(std::floor(p(r, i) * (1 << a)));
    const int y = static_cast<int>(std::floor(p(r, j) * (1 << b)));
    ++counts[static_cast<size_t>(x * (1 << b) + y)];
  }
  return counts;
}

bool oneInEach(const std::vector<int>& counts) {
  return std::all_of(counts.begin(), counts.end(), [](int c) { return c == 1; });
}

// The smallest t for which the 2^m rows form a (t, m, 2)-net in axes (i, j): every elementary
// box of volume 2^(t-m) holds exactly 2^t points.
int netQuality(const Eigen::MatrixXd& p, int i, int j, int m) {
  for (int t = 0; t < m; ++t) {
    bool net = true;
    for (int a = 0; a <= m - t && net; ++a) {
      const std::vector<int> counts = boxCounts(p, i, j, a, m - t - a);
      net = std::all_of(counts.begin(), counts.end(), [&](int c) { return c == (1 << t); });
    }
    if (net) return t;
  }
  return m;
}

// The L2-star discrepancy by Warnock's formula (an independent check of uniformity).
double l2StarDiscrepancy(const Eigen::MatrixXd& x) {
  const double n = static_cast<double>(x.rows());
  const int d = static_cast<int>(x.cols());
  double single = 0.0, pairs = 0.0;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    double p = 1.0;
    for (int k = 0; k < d; ++k) p *= 1.0 - x(i, k) * x(i, k);
    single += p;
    for (Eigen::Index j = 0; j < x.rows(); ++j) {
      double q = 1.0;
      for (int k = 0; k < d; ++k) q *= 1.0 - std::max(x(i, k), x(j, k));
      pairs += q;
    }
  }
  return std::sqrt(std::pow(3.0, -d) - std::pow(2.0, 1 - d) / n * single + pairs / (n * n));
}

}  // namespace

TEST_CASE("Sobol points match the published sequence (Gray-code order, as scipy lists it)",
          "[calibrate]") {
  const SobolSequence sobol(3);
  const double expected[6][3] = {{0, 0, 0},          {0.5, 0.5, 0.5},       {0.75, 0.25, 0.25},
                                 {0.25, 0.75, 0.75}, {0.375, 0.375, 0.625}, {0.875, 0.875, 0.125}};
  for (std::uint32_t i = 0; i < 6; ++i) {
    const Eigen::VectorXd p = sobol.point(i ^ (i >> 1));
    for (int j = 0; j < 3; ++j) CHECK(p[j] == expected[i][j]);
  }
}

TEST_CASE("Sobol points are stratified in every axis and in elementary boxes", "[calibrate]") {
  for (const bool scrambled : {false, true}) {
    const SobolSequence sobol(SobolSequence::maxDimension,
                              scrambled ? std::optional<std::uint64_t>(42) : std::nullopt);
    const Eigen::MatrixXd p = sobol.points(0, 1024);
    for (int j = 0; j < sobol.dimension(); ++j)
      for (int k = 1; k <= 10; ++k) {
        INFO("scrambled " << scrambled << ", axis " << j << ", 2^" << k << " points");
        CHECK(oneInEach(boxCounts(p.topRows(1 << k), j, j, k, 0)));
      }
    // The first two axes form a (0, 2)-sequence: 2^m points, one in each 2^-a x 2^-(m-a) box.
    for (int m = 1; m <= 10; ++m)
      for (int a = 0; a <= m; ++a) {
        INFO("scrambled " << scrambled << ", m " << m << ", a " << a);
        CHECK(oneInEach(boxCounts(p.topRows(1 << m), 0, 1, a, m - a)));
      }
    // A later block of 2^m points (starting at a multiple of 2^m) is a net too.
    CHECK(oneInEach(boxCounts(p.middleRows(256, 256), 3, 3, 8, 0)));
  }
}

TEST_CASE("Every pair of Sobol axes is a good two-dimensional net", "[calibrate]") {
  // With Joe and Kuo's numbers the 120 pairs of the 16 axes have t <= 5 for 1024 points (their
  // search minimised these t-values); a mistyped table entry shows up here.
  const Eigen::MatrixXd p = SobolSequence(SobolSequence::maxDimension).points(0, 1024);
  int worst = 0, sum = 0;
  for (int i = 0; i < SobolSequence::maxDimension; ++i)
    for (int j = i + 1; j < SobolSequence::maxDimension; ++j) {
      const int t = netQuality(p, i, j, 10);
      worst = std::max(worst, t);
      sum += t;
    }
  INFO("worst t " << worst << ", sum of t over the pairs " << sum);
  CHECK(netQuality(p, 0, 1, 10) == 0);
  CHECK(worst <= 5);
  CHECK(sum == 233);  // pinned: the table as published (checked against the Joe-Kuo file)
}

TEST_CASE("Scrambled Sobol designs are seeded and more uniform than random points", "[calibrate]") {
  CHECK(sobolDesign(4, 64, 7) == sobolDesign(4, 64, 7));
  CHECK(sobolDesign(4, 64, 7) != sobolDesign(4, 64, 8));
  CHECK(sobolDesign(4, 64, 7).minCoeff() >= 0.0);
  CHECK(sobolDesign(4, 64, 7).maxCoeff() < 1.0);
  double sobol = 0.0, random = 0.0;
  const int seeds = 8;
  for (int s = 0; s < seeds; ++s) {
    sobol += l2StarDiscrepancy(sobolDesign(4, 64, static_cast<std::uint64_t>(s))) / seeds;
    Rng rng(static_cast<std::uint64_t>(100 + s));
    Eigen::MatrixXd u(64, 4);
    for (Eigen::Index i = 0; i < u.size(); ++i) u.data()[i] = rng.uniform();
    random += l2StarDiscrepancy(u) / seeds;
  }
  INFO("L2-star discrepancy, 64 points in 4-d: Sobol " << sobol << ", random " << random);
  CHECK(sobol < 0.5 * random);
}

TEST_CASE("A maximin Latin hypercube has one point per slice and spreads its points",
          "[calibrate]") {
  const int n = 20, d = 3;
  const Eigen::MatrixXd lhs = maximinLatinHypercube(d, n, 5);
  CHECK(lhs == maximinLatinHypercube(d, n, 5));
  for (int j = 0; j < d; ++j) {
    std::vector<int> slices(n, 0);
    for (int i = 0; i < n; ++i) ++slices[static_cast<size_t>(std::floor(lhs(i, j) * n))];
    CHECK(oneInEach(slices));
  }
  // Against plain random Latin hypercubes (one candidate, no swaps) over several seeds.
  std::vector<double> plain;
  for (std::uint64_t s = 0; s < 9; ++s)
    plain.push_back(minimumDistance(maximinLatinHypercube(d, n, s, {1, 0})));
  std::sort(plain.begin(), plain.end());
  INFO("maximin " << minimumDistance(lhs) << ", best random LHS " << plain.back());
  CHECK(minimumDistance(lhs) > plain.back());
}
