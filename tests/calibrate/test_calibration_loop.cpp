// The whole loop on an analytic stand-in for the twin: two smooth nonlinear "observables" of a
// friction (linear scale) and a cohesion (log scale), with run-to-run scatter and a noisy
// recording, fitted by design + batched EI + posterior in at most 30 evaluations.
#include <catch2/catch.hpp>
#include <cmath>

#include "../input_error_of.h"
#include "analytic_surrogate.h"
#include "graintwin/calibrate/calibrator.h"
#include "graintwin/calibrate/random.h"

using namespace graintwin;
using namespace graintwin::calibrate;
using graintwin::testing::inputErrorOf;

namespace {

const ParameterSpace kSpace({{"friction", 0.1, 1.0, Scale::linear},
                             {"cohesion_energy_density_j_m3", 10.0, 1000.0, Scale::log}});
const double kScatter[2] = {0.5, 0.02};      // deg, kg/s: seed-to-seed
const double kMeasurement[2] = {0.3, 0.02};  // deg, kg/s: the recording's own

// The twin's noise-free response: a pile angle (deg) and a flow rate (kg/s).
Eigen::Vector2d response(const Eigen::VectorXd& values) {
  const double a = values[0];
  const double t = std::log(values[1] / 10.0) / std::log(100.0);
  return {25.0 + 15.0 * a + 6.0 * std::sin(2.5 * a) + 4.0 * t + 2.0 * t * t,
          2.0 * std::exp(-1.2 * a) * (1.0 + 0.5 * t)};
}

struct Outcome {
  Eigen::VectorXd truthUnit;
  std::vector<Target> targets;
  Posterior posterior;
  int runs = 0;
  bool stoppedEarly = false;  // by the stopping rule, before the budget
};

// Stop when the expected gain left is below a tenth of the misfit's run-to-run scatter.
const double kStopFraction = 0.1;

// The posterior the exact response would give: what the surrogates' posterior should match.
Posterior exactPosterior(const std::vector<Target>& targets) {
  using calibrate::testing::AnalyticSurrogate;
  const AnalyticSurrogate angle(
      [](const Eigen::VectorXd& u) { return response(kSpace.fromUnit(u))[0]; });
  const AnalyticSurrogate flow(
      [](const Eigen::VectorXd& u) { return response(kSpace.fromUnit(u))[1]; });
  return samplePosterior(kSpace, {&angle, &flow}, targets, 1);
}

Outcome calibrateOnce(std::uint64_t seed, int budget) {
  Rng rng(deriveSeed(seed, 99));
  Outcome out;
  out.truthUnit = Eigen::Vector2d(0.1 + 0.8 * rng.uniform(), 0.1 + 0.8 * rng.uniform());
  const Eigen::Vector2d truth = response(kSpace.fromUnit(out.truthUnit));
  std::vector<Target> targets;
  const char* names[2] = {"slump.angle_deg", "hopper.flow_kg_s"};
  for (int i = 0; i < 2; ++i) {
    const double sd = std::hypot(kScatter[i], kMeasurement[i]);
    targets.push_back({names[i], truth[i] + sd * rng.normal(), kMeasurement[i], kScatter[i]});
  }
  out.targets = targets;
  Calibrator calibrator(kSpace, targets, seed);
  while (static_cast<int>(calibrator.runs().size()) < budget) {
    const int left = budget - static_cast<int>(calibrator.runs().size());
    const bool design = static_cast<int>(calibrator.runs().size()) < calibrator.designSize();
    if (!design && calibrator.converged(kStopFraction)) {
      out.stoppedEarly = true;
      break;
    }
    const std::vector<Eigen::VectorXd> batch =
        calibrator.ask(design ? calibrator.designSize() : std::min(4, left));
    for (const Eigen::VectorXd& x : batch) {
      Eigen::VectorXd y = response(x);
      for (int i = 0; i < 2; ++i) y[i] += kScatter[i] * rng.normal();
      calibrator.tell({x, y});
    }
  }
  out.runs = static_cast<int>(calibrator.runs().size());
  out.posterior = calibrator.posterior();
  return out;
}

}  // namespace

TEST_CASE(
    "Design + batched EI + posterior recover an analytic twin's parameters in at most 30 runs, "
    "with 95 % intervals that hold the truth",
    "[calibrate]") {
  const int seeds = 10;
  int covered = 0, cases = 0, stopped = 0;
  double meanWidth = 0.0, meanRuns = 0.0;
  for (int s = 0; s < seeds; ++s) {
    const Outcome o = calibrateOnce(static_cast<std::uint64_t>(s), 30);
    const Posterior exact = exactPosterior(o.targets);
    CHECK(o.runs <= 30);
    stopped += o.stoppedEarly;
    meanRuns += static_cast<double>(o.runs) / seeds;
    for (int j = 0; j < 2; ++j) {
      const ParameterEstimate& e = o.posterior.parameters[static_cast<size_t>(j)];
      const double truth = kSpace.fromUnit(j, o.truthUnit[j]);
      const double error = o.posterior.medianUnit[j] - o.truthUnit[j];
      const double sd = std::sqrt(o.posterior.covarianceUnit(j, j));
      const double exactSd = std::sqrt(exact.covarianceUnit(j, j));
      const double width = kSpace.toUnit(j, e.hi95) - kSpace.toUnit(j, e.lo95);
      INFO("seed " << s << ", " << e.name << ": truth " << truth << ", median " << e.median << " ["
                   << e.lo95 << ", " << e.hi95 << "], unit error " << error << ", sd " << sd
                   << "; exact posterior " << exact.parameters[static_cast<size_t>(j)].median
                   << ", sd " << exactSd);
      CHECK(std::abs(error) < 0.15);
      CHECK(std::abs(error) < 3.5 * sd);
      // The surrogates' posterior is the one the exact model gives, to within its own spread;
      // wider where the surrogates are still unsure, never much narrower.
      CHECK(std::abs(o.posterior.medianUnit[j] - exact.medianUnit[j]) < exactSd);
      CHECK(sd > 0.75 * exactSd);
      CHECK(sd < 1.6 * exactSd);
      covered += e.lo95 <= truth && truth <= e.hi95;
      ++cases;
      meanWidth += width / (2 * seeds);
    }
  }
  INFO("coverage " << covered << " / " << cases << ", mean 95 % width " << meanWidth
                   << " of the range; " << stopped << " campaigns stopped by the rule, mean runs "
                   << meanRuns);
  CHECK(covered >= cases - 3);
  CHECK(meanWidth < 0.3);
  CHECK(stopped > 0);  // the rule does stop some campaigns before the budget
}

TEST_CASE("Proposals are a deterministic function of the told runs and the seed", "[calibrate]") {
  const std::vector<Target> targets{{"slump.angle_deg", 38.0, 0.3, 0.5},
                                    {"hopper.flow_kg_s", 1.2, 0.02, 0.02}};
  auto replay = [&](std::uint64_t seed, int told) {
    Calibrator c(kSpace, targets, seed);
    for (const Eigen::VectorXd& x : c.ask(told)) c.tell({x, response(x)});
    return c;
  };
  const Calibrator a = replay(4, 10), b = replay(4, 10);
  const auto batchA = a.ask(3), batchB = b.ask(3);
  for (size_t k = 0; k < 3; ++k) CHECK(batchA[k] == batchB[k]);
  // Pending points change the proposals (they are fantasised), deterministically too.
  const auto withPending = a.ask(2, {batchA[0]});
  CHECK(withPending == b.ask(2, {batchA[0]}));
  CHECK((withPending[0] - batchA[0]).norm() > 1e-6);
  // The design is handed out once: asking during the design with pending points skips them.
  Calibrator fresh(kSpace, targets, 4);
  const auto firstTwo = fresh.ask(2);
  const auto next = fresh.ask(1, firstTwo);
  CHECK(next[0] == fresh.ask(3)[2]);
  // Another seed, another campaign.
  CHECK(replay(5, 10).ask(1)[0] != batchA[0]);
}

TEST_CASE("tell rejects runs that do not fit the campaign, naming what is wrong", "[calibrate]") {
  const std::vector<Target> targets{{"slump.angle_deg", 38.0, 0.3, 0.5}};
  Calibrator c(kSpace, targets, 1);
  const auto outside = inputErrorOf([&] {
    c.tell({Eigen::Vector2d(1.5, 100.0), Eigen::VectorXd::Ones(1)});
  });
  CHECK(outside.location().key == "friction");
  const auto sizes = inputErrorOf([&] {
    c.tell({Eigen::Vector2d(0.5, 100.0), Eigen::VectorXd::Ones(2)});
  });
  CHECK_THAT(sizes.detail(), Catch::Contains("expected 1 observables"));
  const auto nan = inputErrorOf([&] {
    c.tell({Eigen::Vector2d(0.5, 100.0), Eigen::VectorXd::Constant(1, std::nan(""))});
  });
  CHECK(nan.location().key == "slump.angle_deg");
  const auto noUncertainty = inputErrorOf([] { Calibrator(kSpace, {{"x", 1.0, 0.0, 0.0}}, 1); });
  CHECK(noUncertainty.location().key == "x");
  CHECK(c.runs().empty());
}

namespace {

const ParameterSpace kFrictions({{"particle_particle.static_friction", 0.2, 1.0, Scale::linear},
                                 {"particle_particle.rolling_friction", 0.01, 0.4, Scale::linear}});

// A slump angle that depends on the frictions only through one combination, and a hopper
// flow rate that weighs them differently.
Eigen::Vector2d frictionResponse(const Eigen::VectorXd& x) {
  const double combined = x[0] + 1.3 * x[1];
  return {20.0 + 18.0 * std::pow(combined, 0.8), 3.0 * std::exp(-0.4 * x[0] - 3.0 * x[1])};
}

std::vector<Verdict> verdictsAfterLoop(int observables, std::uint64_t seed) {
  Rng rng(seed);
  const Eigen::Vector2d truth = frictionResponse(Eigen::Vector2d(0.6, 0.15));
  const std::vector<Target> all{{"slump.angle_deg", truth[0] + 0.5 * rng.normal(), 0.3, 0.4},
                                {"hopper.flow_kg_s", truth[1] + 0.02 * rng.normal(), 0.01, 0.015}};
  const std::vector<Target> targets(all.begin(), all.begin() + observables);
  Calibrator c(kFrictions, targets, seed);
  while (c.runs().size() < 24)
    for (const Eigen::VectorXd& x : c.ask(c.runs().empty() ? c.designSize() : 4)) {
      const Eigen::Vector2d y = frictionResponse(x);
      c.tell({x, y.head(observables) +
                     Eigen::Vector2d(0.4 * rng.normal(), 0.015 * rng.normal()).head(observables)});
    }
  return c.verdicts(c.posterior());
}

}  // namespace

TEST_CASE(
    "From the loop's surrogates: one slump angle cannot separate the frictions, "
    "an added flow rate can",
    "[calibrate]") {
  for (const std::uint64_t seed : {1u, 2u}) {
    const std::vector<Verdict> angleOnly = verdictsAfterLoop(1, seed);
    REQUIRE(!angleOnly.empty());
    INFO(angleOnly.front().text);
    CHECK(angleOnly.front().parameters == std::vector<int>{0, 1});
    CHECK(angleOnly.front().kind != VerdictKind::unconstrained);
    CHECK_THAT(angleOnly.front().text,
               Catch::Contains("not separately identifiable") || Catch::Contains("ridge"));
    // The surrogates' sensitivities in the parameters' units: the angle's 1 : 1.3.
    const std::string& text = angleOnly.front().text;
    const std::string ratioLabel = "slump.angle_deg 1 : ";
    REQUIRE(text.find(ratioLabel) != std::string::npos);
    CHECK(std::stod(text.substr(text.find(ratioLabel) + ratioLabel.size())) ==
          Approx(1.3).margin(0.1));
    const std::vector<Verdict> both = verdictsAfterLoop(2, seed);
    for (const Verdict& v : both) INFO(v.text);
    CHECK(both.empty());
  }
}

TEST_CASE("Replicate runs at the same parameters are fine for the surrogates and the proposals",
          "[calibrate]") {
  const std::vector<Target> targets{{"slump.angle_deg", 38.0, 0.3, 0.5},
                                    {"hopper.flow_kg_s", 1.2, 0.02, 0.02}};
  Calibrator c(kSpace, targets, 9);
  Rng rng(9);
  for (const Eigen::VectorXd& x : c.ask(c.designSize())) c.tell({x, response(x)});
  const Eigen::VectorXd best = c.runs().front().parameters;
  for (int k = 0; k < 4; ++k) {  // four seeds at one point, as the twin's replicates
    Eigen::VectorXd y = response(best);
    y[0] += 0.5 * rng.normal();
    y[1] += 0.02 * rng.normal();
    c.tell({best, y});
  }
  const auto batch = c.ask(4);
  REQUIRE(batch.size() == 4);
  for (const Eigen::VectorXd& x : batch)
    CHECK((kSpace.toUnit(x) - kSpace.toUnit(best)).norm() >= 0.02);
  const Posterior post = c.posterior();
  CHECK(post.samplesUnit.rows() > 1000);
  CHECK(std::isfinite(c.expectedImprovementLeft()));
}

TEST_CASE("One parameter from three repeat recordings: few runs, honest intervals", "[calibrate]") {
  const ParameterSpace space({{"particle_particle.rolling_friction", 0.01, 0.4, Scale::linear}});
  auto angle = [](double muR) { return 22.0 + 45.0 * muR - 40.0 * muR * muR; };  // deg
  const double scatter = 0.6, measurement = 0.3;                                 // deg
  int covered = 0;
  const int hidden = 8;
  for (int h = 0; h < hidden; ++h) {
    Rng rng(deriveSeed(77, static_cast<std::uint64_t>(h)));
    const double truth = 0.05 + 0.3 * rng.uniform();
    std::vector<Target> targets;
    for (int k = 0; k < 3; ++k)  // the same slump repeated: three recordings, three piles
      targets.push_back({std::string("slump-").append(std::to_string(k + 1)).append(".angle_deg"),
                         angle(truth) + std::hypot(scatter, measurement) * rng.normal(),
                         measurement, scatter, "slump.angle_deg"});
    Calibrator c(space, targets, static_cast<std::uint64_t>(h));
    while (c.runs().size() < 16 &&
           (static_cast<int>(c.runs().size()) < c.designSize() || !c.converged(0.1)))
      for (const Eigen::VectorXd& x : c.ask(c.runs().empty() ? c.designSize() : 2)) {
        const double y = angle(x[0]) + scatter * rng.normal();  // one run, compared with all three
        c.tell({x, Eigen::Vector3d(y, y, y)});
      }
    const Posterior post = c.posterior();
    const ParameterEstimate& e = post.parameters[0];
    // The analytic posterior sd: sigma / sqrt(3) over the slope at the truth.
    const double sdExpected =
        std::hypot(scatter, measurement) / std::sqrt(3.0) / (45.0 - 80.0 * truth);
    const double sd = std::sqrt(post.covarianceUnit(0, 0)) * 0.39;
    INFO("truth " << truth << ": median " << e.median << " [" << e.lo95 << ", " << e.hi95
                  << "], sd " << sd << " (analytic " << sdExpected << "), " << c.runs().size()
                  << " runs");
    CHECK(c.runs().size() <= 16);
    CHECK(c.runs().size() >= static_cast<size_t>(c.designSize() + 2));
    CHECK(std::abs(e.median - truth) < 3.0 * sd);
    // Never more certain than the three recordings allow; wider by the surrogate's own
    // uncertainty after a dozen noisy runs, but not much.
    CHECK(sd > 0.9 * sdExpected);
    CHECK(sd < 2.0 * sdExpected);
    covered += e.lo95 <= truth && truth <= e.hi95;
  }
  CHECK(covered >= hidden - 1);
}

TEST_CASE("Targets sharing an observable must agree on its scatter and its run values",
          "[calibrate]") {
  const ParameterSpace space({{"p", 0.0, 1.0, Scale::linear}});
  const auto scatter = inputErrorOf([&] {
    Calibrator(space, {{"a-1", 1.0, 0.1, 0.2, "a"}, {"a-2", 1.1, 0.1, 0.3, "a"}}, 1);
  });
  CHECK(scatter.location().key == "a-2");
  Calibrator c(space, {{"a-1", 1.0, 0.1, 0.2, "a"}, {"a-2", 1.1, 0.1, 0.2, "a"}}, 1);
  const auto values = inputErrorOf([&] {
    c.tell({Eigen::VectorXd::Constant(1, 0.5), Eigen::Vector2d(1.0, 1.2)});
  });
  CHECK(values.location().key == "a-2");
  c.tell({Eigen::VectorXd::Constant(1, 0.5), Eigen::Vector2d(1.0, 1.0)});
  c.tell({Eigen::VectorXd::Constant(1, 0.7), Eigen::Vector2d(1.3, 1.3)});
  const auto surrogates = c.observableSurrogates();
  CHECK(surrogates[0] == surrogates[1]);
}

TEST_CASE("A Latin-hypercube start, and too many parameters refused", "[calibrate]") {
  const std::vector<Target> targets{{"slump.angle_deg", 38.0, 0.3, 0.5},
                                    {"hopper.flow_kg_s", 1.2, 0.02, 0.02}};
  CalibratorOptions options;
  options.design = DesignKind::maximinLatinHypercube;
  options.designSize = 6;
  Calibrator c(kSpace, targets, 3, options);
  const auto design = c.ask(6);
  for (int j = 0; j < 2; ++j) {  // one point in each sixth of each axis
    std::vector<int> slices(6, 0);
    for (const Eigen::VectorXd& x : design)
      ++slices[static_cast<size_t>(kSpace.toUnit(j, x[j]) * 6)];
    CHECK(slices == std::vector<int>(6, 1));
  }
  for (const Eigen::VectorXd& x : design) c.tell({x, response(x)});
  CHECK(c.ask(2).size() == 2);
  std::vector<Parameter> many;
  for (int j = 0; j < 17; ++j) many.push_back({std::string(1, 'a' + j), 0.0, 1.0, Scale::linear});
  const auto tooMany = inputErrorOf([&] { Calibrator(ParameterSpace(many), targets, 1); });
  CHECK_THAT(tooMany.detail(), Catch::Contains("at most 16 parameters"));
}
