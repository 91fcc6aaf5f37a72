// Size distributions: number fractions by number and by mass, continuous laws within their
// bounds with the analytic mean, reproducibility from the seed.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "graintwin/sim/size_distribution.h"

using namespace graintwin::sim;

namespace {

std::map<double, double> numberFractions(const std::vector<double>& radii) {
  std::map<double, double> f;
  for (double r : radii) f[r] += 1.0 / radii.size();
  return f;
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }

double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}

double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace

TEST_CASE("discrete by number: the number fractions are the given fractions", "[sim][size]") {
  SizeDistributionDef d;
  d.kind = SizeDistributionDef::Kind::discrete;
  d.radii = {1e-3, 2e-3, 3e-3};
  d.fractions = {0.2, 0.5, 0.3};
  Random random(7);
  const auto r = sampleRadii(d, 1000, random);
  REQUIRE(r.size() == 1000);
  const auto f = numberFractions(r);
  CHECK(f.at(1e-3) == Approx(0.2).margin(1e-3));
  CHECK(f.at(2e-3) == Approx(0.5).margin(1e-3));
  CHECK(f.at(3e-3) == Approx(0.3).margin(1e-3));
  // Classes are mixed, not in blocks: the first 100 hold more than one class.
  CHECK(numberFractions({r.begin(), r.begin() + 100}).size() == 3);
  // Fractions are normalised on use.
  d.fractions = {2, 5, 3};
  Random random2(7);
  CHECK(numberFractions(sampleRadii(d, 1000, random2)).at(2e-3) == Approx(0.5).margin(1e-3));
}

TEST_CASE("discrete by mass: number fraction proportional to f_k / r_k^3", "[sim][size]") {
  SizeDistributionDef d;
  d.kind = SizeDistributionDef::Kind::discrete;
  d.basis = SizeDistributionDef::Basis::mass;
  d.radii = {1e-3, 2e-3};
  d.fractions = {0.5, 0.5};
  // Equal masses: 8 times as many small spheres as large: number fractions 8/9 and 1/9.
  Random random(3);
  const auto r = sampleRadii(d, 9000, random);
  const auto f = numberFractions(r);
  CHECK(f.at(1e-3) == Approx(8.0 / 9.0).margin(1e-3));
  CHECK(f.at(2e-3) == Approx(1.0 / 9.0).margin(1e-3));
  // And the mass fractions of the sample are the given ones.
  double m_small = 0, m_total = 0;
  for (double x : r) {
    m_total += x * x * x;
    if (x == 1e-3) m_small += x * x * x;
  }
  CHECK(m_small / m_total == Approx(0.5).margin(1e-3));
}

TEST_CASE("uniform: within bounds, mean (a+b)/2 by number, 2ab/(a+b) by mass", "[sim][size]") {
  SizeDistributionDef d;
  d.kind = SizeDistributionDef::Kind::uniform;
  d.min_radius = 1e-3;
  d.max_radius = 3e-3;
  const size_t n = 40000;
  Random random(11);
  const auto r = sampleRadii(d, n, random);
  CHECK(*std::min_element(r.begin(), r.end()) >= 1e-3);
  CHECK(*std::max_element(r.begin(), r.end()) <= 3e-3);
  // Statistical tolerance: 5 standard errors of the mean.
  const double se = stddev(r) / std::sqrt(double(n));
  CHECK(std::abs(mean(r) - 2e-3) < 5 * se);
  // Standard deviation of a uniform law: (b - a)/sqrt(12).
  CHECK(stddev(r) == Approx(2e-3 / std::sqrt(12.0)).epsilon(0.02));

  // By mass: the number density is proportional to r^-3 on [a, b], whose mean is
  // int r^-2 / int r^-3 = (1/a - 1/b) / ((1/a^2 - 1/b^2)/2) = 2ab/(a+b) = 1.5 mm.
  d.basis = SizeDistributionDef::Basis::mass;
  Random random2(11);
  const auto rm = sampleRadii(d, n, random2);
  CHECK(*std::min_element(rm.begin(), rm.end()) >= 1e-3);
  CHECK(*std::max_element(rm.begin(), rm.end()) <= 3e-3);
  CHECK(std::abs(mean(rm) - 1.5e-3) < 5 * stddev(rm) / std::sqrt(double(n)));
}

TEST_CASE("lognormal: within the truncation, truncated-lognormal mean", "[sim][size]") {
  SizeDistributionDef d;
  d.kind = SizeDistributionDef::Kind::lognormal;
  d.median_radius = 2e-3;
  d.sigma = 0.3;
  d.min_radius = 1.5e-3;
  d.max_radius = 4e-3;
  const size_t n = 40000;
  Random random(5);
  const auto r = sampleRadii(d, n, random);
  CHECK(*std::min_element(r.begin(), r.end()) >= d.min_radius);
  CHECK(*std::max_element(r.begin(), r.end()) <= d.max_radius);
  // Mean of a lognormal (mu = ln median, sigma) truncated to [a, b]:
  // exp(mu + s^2/2) [Phi((ln b - mu - s^2)/s) - Phi((ln a - mu - s^2)/s)] / [Phi((ln b - mu)/s) - Phi((ln a - mu)/s)].
  const double mu = std::log(d.median_radius), s = d.sigma;
  const double la = std::log(d.min_radius), lb = std::log(d.max_radius);
  const double expected = std::exp(mu + s * s / 2) * (Phi((lb - mu - s * s) / s) - Phi((la - mu - s * s) / s)) /
                          (Phi((lb - mu) / s) - Phi((la - mu) / s));
  CHECK(std::abs(mean(r) - expected) < 5 * stddev(r) / std::sqrt(double(n)));
  // Median of the untruncated part above a: for a check that the law is not uniform, half of
  // the draws lie below the truncated median.
  std::vector<double> sorted = r;
  std::sort(sorted.begin(), sorted.end());
  const double pa = Phi((la - mu) / s), pb = Phi((lb - mu) / s);
  // Fraction below the untruncated median 2 mm: (0.5 - pa) / (pb - pa).
  const double below = std::lower_bound(sorted.begin(), sorted.end(), 2e-3) - sorted.begin();
  CHECK(below / n == Approx((0.5 - pa) / (pb - pa)).margin(0.01));
}

TEST_CASE("the same seed gives the same radii, another seed other radii", "[sim][size]") {
  for (auto kind : {SizeDistributionDef::Kind::discrete, SizeDistributionDef::Kind::uniform,
                    SizeDistributionDef::Kind::lognormal, SizeDistributionDef::Kind::normal}) {
    SizeDistributionDef d;
    d.kind = kind;
    d.radii = {1e-3, 2e-3};
    d.fractions = {1, 1};
    d.min_radius = 1e-3;
    d.max_radius = 3e-3;
    d.median_radius = 2e-3;
    d.sigma = 0.2;
    d.mean_radius = 2e-3;
    d.std_radius = 0.4e-3;
    Random a(42), b(42), c(43);
    const auto ra = sampleRadii(d, 500, a);
    CHECK(ra == sampleRadii(d, 500, b));
    CHECK(ra != sampleRadii(d, 500, c));
  }
}

TEST_CASE("validate refuses bad distributions", "[sim][size]") {
  SizeDistributionDef d;
  d.kind = SizeDistributionDef::Kind::uniform;
  d.min_radius = 2e-3;
  d.max_radius = 1e-3;
  CHECK_FALSE(validate(d).empty());
  d.kind = SizeDistributionDef::Kind::discrete;
  d.radii = {1e-3};
  d.fractions = {0.5, 0.5};
  CHECK_FALSE(validate(d).empty());
  d.fractions = {0.0};
  CHECK_FALSE(validate(d).empty());
  d.fractions = {1.0};
  CHECK(validate(d).empty());
  CHECK(maxRadius(d) == 1e-3);
}
