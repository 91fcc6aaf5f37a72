// The adequacy test (diagnose/adequacy.h): the chi-square tail against closed forms, the
// verdicts, and its false-alarm rate on pure noise.
#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "graintwin/diagnose/adequacy.h"
#include "graintwin/diagnose/chi_square.h"

using namespace graintwin::diagnose;

namespace {

std::vector<Residual> residualsOf(const std::vector<double>& z) {
  std::vector<Residual> r;
  for (size_t k = 0; k < z.size(); ++k)
    r.push_back({"rec", "obs" + std::to_string(k), "deg", z[k], 0, 1, z[k]});
  return r;
}

}  // namespace

TEST_CASE("chi-square tail matches its closed forms", "[diagnose]") {
  for (double x : {0.01, 0.5, 1.0, 3.841458820694124, 7.0, 20.0, 60.0}) {
    // 1 dof: P(|N| > sqrt x); 2 dof: exp(-x/2); 4 dof: exp(-x/2)(1 + x/2).
    CHECK(chiSquareSurvival(x, 1) ==
          Approx(std::erfc(std::sqrt(x / 2))).epsilon(1e-12).margin(1e-300));
    CHECK(chiSquareSurvival(x, 2) == Approx(std::exp(-x / 2)).epsilon(1e-12));
    CHECK(chiSquareSurvival(x, 4) == Approx(std::exp(-x / 2) * (1 + x / 2)).epsilon(1e-12));
  }
  // Tabulated quantiles: 95 % of chi-square(1) lies below 3.841, 99 % of chi-square(10) below
  // 23.209.
  CHECK(chiSquareSurvival(3.841458820694124, 1) == Approx(0.05).epsilon(1e-9));
  CHECK(chiSquareSurvival(23.20925116, 10) == Approx(0.01).epsilon(1e-6));
  CHECK(chiSquareSurvival(0, 3) == 1.0);
}

TEST_CASE("adequacy: noise-sized residuals pass, large ones fail", "[diagnose]") {
  const Adequacy fine = testAdequacy(residualsOf({1.0, -0.5, 0.8, -1.2}));
  CHECK(fine.dof == 4);
  CHECK(fine.chi_square == Approx(1 + 0.25 + 0.64 + 1.44));
  CHECK(fine.p_value == Approx(std::exp(-3.33 / 2) * (1 + 3.33 / 2)));
  CHECK(fine.adequate);
  CHECK(fine.text.find("no missing effect") != std::string::npos);
  const Adequacy off = testAdequacy(residualsOf({-4.0, -3.5, 0.3, -2.8}));
  CHECK_FALSE(off.adequate);
  CHECK(off.p_value < 1e-4);
  CHECK(off.text.find("misses something") != std::string::npos);
  CHECK(testAdequacy({}).adequate);
}

TEST_CASE("adequacy: pure noise is flagged at the test's level", "[diagnose]") {
  // 4000 sets of 6 standard normal residuals at alpha 0.05: the false alarms are binomial
  // (n 4000, p 0.05: sd 13.8), so 200 +- 55 (4 sd).
  std::mt19937_64 random(20261222);
  std::normal_distribution<double> normal;
  int alarms = 0;
  for (int k = 0; k < 4000; ++k) {
    std::vector<double> z(6);
    for (double& v : z) v = normal(random);
    alarms += testAdequacy(residualsOf(z), 0.05).adequate ? 0 : 1;
  }
  CHECK(alarms > 145);
  CHECK(alarms < 255);
}
