#include <catch2/catch.hpp>

#include "analytic_surrogate.h"
#include "graintwin/calibrate/identifiability.h"

using namespace graintwin::calibrate;
using graintwin::calibrate::testing::AnalyticSurrogate;

namespace {

const ParameterSpace kSpace({{"mu_s", 0.5, 2.0, Scale::linear}, {"mu_r", 0.5, 2.0, Scale::linear}});

double valueOf(int j, const Eigen::VectorXd& u) {
  return kSpace.fromUnit(j, u[j]);
}

struct Problem {
  std::vector<const Surrogate*> surrogates;
  std::vector<Target> targets;
};

std::vector<Verdict> verdictsOf(const Problem& p, const Sensitivities& candidates = {}) {
  const Posterior post = samplePosterior(kSpace, p.surrogates, p.targets, 3);
  return identifiabilityVerdicts(
      kSpace, post, sensitivitiesAt(p.surrogates, p.targets, post.medianUnit), candidates);
}

}  // namespace

TEST_CASE("y = f(a b) is flagged: the two are not separately identifiable", "[calibrate]") {
  const AnalyticSurrogate product(
      [](const Eigen::VectorXd& u) { return std::tanh(valueOf(0, u) * valueOf(1, u)); });
  const Problem p{{&product}, {{"slump.angle", std::tanh(1.2), 0.01, 0.005}}};
  Sensitivities candidates;
  candidates.observables = {"hopper.flow_rate", "slump.height"};
  candidates.jacobian.resize(2, 2);
  candidates.jacobian << 1.0, 0.0,  // moves with mu_s only: separates
      1.0, 1.1;                     // the same ratio as the product's: does not
  const std::vector<Verdict> verdicts = verdictsOf(p, candidates);
  REQUIRE(!verdicts.empty());
  const Verdict& v = verdicts.front();
  INFO(v.text);
  CHECK(v.parameters == std::vector<int>{0, 1});
  CHECK((v.kind == VerdictKind::correlatedPair || v.kind == VerdictKind::ridge));
  CHECK_THAT(v.text, Catch::Contains("mu_s") && Catch::Contains("mu_r"));
  CHECK_THAT(v.text, Catch::Contains("hopper.flow_rate"));
  CHECK(v.separatingCandidates == std::vector<std::string>{"hopper.flow_rate"});
  // The free direction runs along a b = const, where mu_s rises as mu_r falls.
  CHECK(v.freeDirection[0] * v.freeDirection[1] < 0.0);
}

TEST_CASE("y1 = a, y2 = b: both identifiable, nothing flagged", "[calibrate]") {
  const AnalyticSurrogate first([](const Eigen::VectorXd& u) { return valueOf(0, u); });
  const AnalyticSurrogate second([](const Eigen::VectorXd& u) { return valueOf(1, u); });
  const Problem p{{&first, &second}, {{"a", 1.1, 0.02, 0.01}, {"b", 0.8, 0.02, 0.01}}};
  const std::vector<Verdict> verdicts = verdictsOf(p);
  for (const Verdict& v : verdicts) INFO(v.text);
  CHECK(verdicts.empty());
}

TEST_CASE("A linear ridge is stated as the combination the data fix", "[calibrate]") {
  // y = mu_s + 1.3 mu_r: the data fix mu_s + 1.3 mu_r and nothing else.
  const AnalyticSurrogate sum(
      [](const Eigen::VectorXd& u) { return valueOf(0, u) + 1.3 * valueOf(1, u); });
  const Problem p{{&sum}, {{"slump.angle", 2.5, 0.01, 0.0}}};
  const std::vector<Verdict> verdicts = verdictsOf(p);
  REQUIRE(!verdicts.empty());
  INFO(verdicts.front().text);
  CHECK(verdicts.front().kind == VerdictKind::correlatedPair);
  CHECK(verdicts.front().correlation < -0.9);
  CHECK_THAT(verdicts.front().text, Catch::Contains("mu_s + 1.3 mu_r = const"));
  CHECK_THAT(verdicts.front().text, Catch::Contains("slump.angle 1 : 1.3"));
}

TEST_CASE("A parameter no observable depends on is reported unconstrained", "[calibrate]") {
  const AnalyticSurrogate first([](const Eigen::VectorXd& u) { return valueOf(0, u); });
  const Problem p{{&first}, {{"a", 1.1, 0.02, 0.0}}};
  const std::vector<Verdict> verdicts = verdictsOf(p);
  REQUIRE(verdicts.size() == 1);
  INFO(verdicts.front().text);
  CHECK(verdicts.front().kind == VerdictKind::unconstrained);
  CHECK(verdicts.front().parameters == std::vector<int>{1});
  CHECK_THAT(verdicts.front().text, Catch::StartsWith("mu_r is not constrained"));
}

TEST_CASE("Three parameters trading off together are reported as a ridge", "[calibrate]") {
  // y = a + b + c: no pair is correlated beyond 0.9, but the data fix only the sum.
  const ParameterSpace space({{"a", 0.0, 1.0, Scale::linear},
                              {"b", 0.0, 1.0, Scale::linear},
                              {"c", 0.0, 1.0, Scale::linear}});
  const AnalyticSurrogate sum([](const Eigen::VectorXd& u) { return u.sum(); });
  const std::vector<Target> targets{{"y", 1.5, 0.01, 0.0}};
  const Posterior post = samplePosterior(space, {&sum}, targets, 4);
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) CHECK(std::abs(post.correlation(a, b)) < 0.9);
  const std::vector<Verdict> verdicts =
      identifiabilityVerdicts(space, post, sensitivitiesAt({&sum}, targets, post.medianUnit));
  REQUIRE(!verdicts.empty());
  INFO(verdicts.front().text);
  CHECK(verdicts.front().kind == VerdictKind::ridge);
  CHECK(verdicts.front().parameters.size() >= 2);
  CHECK_THAT(verdicts.front().text, Catch::StartsWith("the posterior has a ridge"));
  // The free direction keeps the sum: perpendicular to (1, 1, 1).
  CHECK(std::abs(verdicts.front().freeDirection.sum()) < 0.05);
}
