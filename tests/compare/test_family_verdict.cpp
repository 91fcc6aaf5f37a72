// Student's t quantiles against published tables and closed forms, and the family-wise verdict's
// claim checked by simulation: with six metrics of a parameter-correct model, judged one by one
// at 95 %, about 26 % of recordings fail somewhere; judged family-wise, 5 %.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "graintwin/compare/family_verdict.h"
#include "graintwin/compare/replicate_spread.h"
#include "graintwin/core/student_t.h"
#include "graintwin/core/error.h"

using namespace graintwin;
using namespace graintwin::compare;
using namespace graintwin::stats;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kPi = std::acos(-1.0);

// A metric whose value is the mean of `sim` minus `exp` (no measurement uncertainty), judged
// with a tolerance far inside the scatter, as attachSpread (replicate_comparison.cpp) does.
Metric replicatedMetric(const std::string& key, const std::vector<double>& sim, double exp) {
  Metric m;
  m.key = key;
  m.tolerance = 1e-6;
  const ReplicateSpread s = replicateSpread(sim, exp, 0);
  m.value = s.residual;
  m.replicates = MetricReplicates{sim, s};
  m.verdict = judgedVerdict(m);
  return m;
}

}  // namespace

TEST_CASE("Student's t: the CDF's closed forms and the tables' quantiles", "[compare][student_t]") {
  for (double t : {-3.0, -0.5, 0.0, 0.7, 2.0, 10.0}) {
    INFO(t);
    CHECK(studentTCdf(t, 1) == Approx(0.5 + std::atan(t) / kPi).margin(1e-12));  // Cauchy
    CHECK(studentTCdf(t, 2) == Approx(0.5 + t / (2 * std::sqrt(2 + t * t))).margin(1e-12));
    CHECK(studentTCdf(t, kInf) == Approx(0.5 * std::erfc(-t / std::sqrt(2.0))).margin(1e-15));
  }
  // Published two-sided tables (e.g. NIST/SEMATECH e-Handbook 1.3.6.7.2), 3 decimals.
  CHECK(studentTQuantile(0.975, 1) == Approx(12.706).margin(5e-4));
  CHECK(studentTQuantile(0.975, 4) == Approx(2.776).margin(5e-4));
  CHECK(studentTQuantile(0.975, 10) == Approx(2.228).margin(5e-4));
  CHECK(studentTQuantile(0.995, 10) == Approx(3.169).margin(5e-4));
  CHECK(studentTQuantile(0.9995, 5) == Approx(6.869).margin(5e-4));
  CHECK(studentTQuantile(0.95, 30) == Approx(1.697).margin(5e-4));
  CHECK(studentTQuantile(0.975, kInf) == Approx(1.959964).margin(1e-6));
  CHECK(studentTQuantile(0.995, kInf) == Approx(2.575829).margin(1e-6));
  CHECK(studentTQuantile(0.025, 4) == Approx(-2.776).margin(5e-4));
  // The rounded table of the per-metric verdicts agrees with the function at every whole dof.
  for (int dof = 1; dof <= 30; ++dof) {
    INFO(dof);
    CHECK(studentT975(dof) == Approx(studentTQuantile(0.975, dof)).margin(6e-4));
  }
  // A fractional dof lies between its neighbours.
  CHECK(studentTQuantile(0.975, 2.5) < studentTQuantile(0.975, 2));
  CHECK(studentTQuantile(0.975, 2.5) > studentTQuantile(0.975, 3));
  CHECK_THROWS_AS(studentTQuantile(1.0, 3), Error);
  CHECK_THROWS_AS(studentTCdf(1.0, 0), Error);
}

TEST_CASE("six metrics of a correct model: 26 % fail one at 95 % each, 5 % family-wise",
          "[compare][family]") {
  // Each trial: six independent metrics, each the mean of 8 simulated replicates minus one
  // recording, all drawn from the same normal law (the model is right). d / u_c is then
  // exactly Student's t with 7 dof, which the verdicts' coverage factors assume.
  std::mt19937_64 rng(20261222);
  std::normal_distribution<double> draw(0.0, 1.0);
  const int trials = 20000;
  int any_individual = 0, family_fails = 0, rescued = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<Metric> metrics;
    for (int k = 0; k < 6; ++k) {
      std::vector<double> sim(8);
      for (double& v : sim) v = draw(rng);
      metrics.push_back(replicatedMetric("m" + std::to_string(k), sim, draw(rng)));
    }
    bool any = false;
    for (const Metric& m : metrics) any |= m.verdict == Verdict::fail;
    const FamilyVerdict f = familyVerdict(metrics);
    REQUIRE(f.judged == 6);
    any_individual += any;
    family_fails += !f.passed;
    rescued += any && f.passed;
  }
  const double individual = double(any_individual) / trials, family = double(family_fails) / trials;
  // 1 - 0.95^6 = 0.265 and 0.05; the binomial standard error over 20,000 trials is 0.003 and
  // 0.0015: the intervals are four of them wide.
  CHECK(individual == Approx(1 - std::pow(0.95, 6)).margin(0.013));
  CHECK(family == Approx(0.05).margin(0.006));
  CHECK(rescued > 0);
}

TEST_CASE("the family-wise bound: Sidak's level, k from t, and a real error still fails",
          "[compare][family]") {
  // Four metrics, 8 replicates each with spread 1 and no measurement uncertainty: u_c =
  // sqrt(1 + 1/8), nu = 7; per metric 0.95^(1/4) = 0.98726, k = t_0.99363(7) = 3.5.
  std::vector<Metric> metrics;
  const std::vector<double> unit_spread = {-1.5, -1, -0.5, 0, 0, 0.5, 1, 1.5};
  double s2 = 0;
  for (double v : unit_spread) s2 += v * v;
  const double s = std::sqrt(s2 / 7), u_c = s * std::sqrt(1 + 1.0 / 8);
  auto shifted = [&](double d) {
    std::vector<double> v = unit_spread;
    for (double& x : v) x += d;
    return v;
  };
  const double k95 = studentTQuantile(0.975, 7);
  const double k_fw = studentTQuantile(0.5 * (1 + std::pow(0.95, 0.25)), 7);
  CHECK(k_fw > k95);
  metrics.push_back(replicatedMetric("inside", shifted(0.5 * k95 * u_c), 0));
  metrics.push_back(replicatedMetric("between", shifted(0.5 * (k95 + k_fw) * u_c), 0));
  metrics.push_back(replicatedMetric("inside_too", shifted(-0.2 * u_c), 0));
  metrics.push_back(replicatedMetric("far", shifted(3 * k_fw * u_c), 0));
  Metric untested;
  untested.key = "no_tolerance";
  metrics.push_back(untested);
  const FamilyVerdict f = familyVerdict(metrics);
  CHECK(f.judged == 4);
  CHECK(f.per_metric_level == Approx(std::pow(0.95, 0.25)));
  REQUIRE(f.bounds.size() == 4);
  CHECK(f.bounds[1].coverage_factor == Approx(k_fw));
  CHECK(f.bounds[1].threshold == Approx(k_fw * u_c));
  CHECK(metrics[1].verdict == Verdict::fail);  // out at 95 % on its own ...
  CHECK(f.bounds[1].within);                   // ... within the family-wise bound
  CHECK(f.within_family_only == std::vector<std::string>{"between"});
  CHECK(f.outside == std::vector<std::string>{"far"});
  CHECK_FALSE(f.passed);
  metrics.pop_back();
  metrics.erase(metrics.begin() + 3);
  CHECK(familyVerdict(metrics).passed);
  CHECK_THROWS_AS(familyVerdict(metrics, 1.0), Error);
}
