// The simulation replicates' spread against hand computations: the combined uncertainty, the
// Welch-Satterthwaite degrees of freedom and Student's t, the bands of profiles and signals,
// and a comparison whose verdicts weigh the difference against both uncertainties.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "graintwin/compare/metrics_json.h"
#include "graintwin/compare/replicate_comparison.h"
#include "graintwin/compare/report_html.h"
#include "graintwin/compare/replicate_spread.h"
#include "graintwin/core/error.h"
#include "graintwin/core/units.h"

using namespace graintwin;
using namespace graintwin::compare;

namespace {

constexpr double mm = units::mm, deg = units::deg;

// A symmetric cone of height H and flank angle a about x = c on a 1 mm grid over +-100 mm.
PileProfile cone(double H, double a, double c) {
  PileProfile p;
  for (int k = -100; k <= 100; ++k) {
    const double x = k * mm;
    p.x.push_back(x);
    p.h.push_back(std::max(0.0, H - std::abs(x - c) * std::tan(a)));
  }
  return p;
}

Observables pileSide(double H, double angle_left, double angle_right, double shift = 0) {
  Observables o;
  o.label = "side";
  o.pile = PileData{};
  o.pile->profile = cone(H, 30 * deg, shift);
  o.pile->pile_height = Quantity{H, 0.5 * mm};
  o.pile->angle_left = Quantity{angle_left, 0.5 * deg};
  o.pile->angle_right = Quantity{angle_right, std::nullopt};
  return o;
}

const Metric& metric(const Comparison& c, const std::string& key) {
  for (const Metric& m : c.metrics)
    if (m.key == key) return m;
  FAIL("no metric " << key);
  throw;
}

}  // namespace

TEST_CASE("the replicates' spread and combined uncertainty follow the hand computation",
          "[compare][replicates]") {
  // values 1, 2, 3, 6 against 2 +- 0.5: mean 3, s^2 = (4 + 1 + 0 + 9) / 3 = 14/3,
  // u_c^2 = 0.25 + 14/3 * 5/4 = 6.08333, nu = 3 u_c^4 / (35/6)^2 = 3.2627 -> t(3) = 3.182.
  const ReplicateSpread r = replicateSpread({1, 2, 3, 6}, 2, 0.5);
  CHECK(r.replicates == 4);
  CHECK(r.mean == Approx(3));
  CHECK(r.spread == Approx(std::sqrt(14.0 / 3)));
  CHECK(r.combined_uncertainty == Approx(std::sqrt(0.25 + 14.0 / 3 * 1.25)));
  CHECK(r.residual == Approx(1));
  CHECK(r.normalised_residual == Approx(1 / std::sqrt(0.25 + 14.0 / 3 * 1.25)));
  CHECK(r.degrees_of_freedom == Approx(3 * std::pow(6.083333333, 2) / std::pow(35.0 / 6, 2)));
  CHECK(r.coverage_factor == Approx(3.182));
  CHECK(r.expanded_uncertainty() == Approx(3.182 * 2.4664414));
  // One replicate: no spread, the measurement alone, the normal quantile.
  const ReplicateSpread one = replicateSpread({5}, 4, 0.5);
  CHECK(one.spread == 0);
  CHECK(one.combined_uncertainty == Approx(0.5));
  CHECK(one.normalised_residual == Approx(2));
  CHECK(std::isinf(one.degrees_of_freedom));
  CHECK(one.coverage_factor == Approx(1.96));
  // No uncertainty at all: 0 for no residual, infinite otherwise.
  CHECK(replicateSpread({2, 2}, 2, 0).normalised_residual == 0);
  CHECK(std::isinf(replicateSpread({3, 3}, 2, 0).normalised_residual));
  CHECK_THROWS_AS(replicateSpread({}, 0, 0), Error);
  // From summary figures (a profile RMSE): residual 2, u 1, s 3 over N = 9:
  // u_c^2 = 1 + 9 * 10 / 9 = 11, nu = 8 * 121 / 100 = 9.68 -> t(9) = 2.262.
  const ReplicateSpread summary = combinedSpread(2, 1, 3, 9);
  CHECK(summary.combined_uncertainty == Approx(std::sqrt(11.0)));
  CHECK(summary.degrees_of_freedom == Approx(9.68));
  CHECK(summary.coverage_factor == Approx(2.262));
}

TEST_CASE("Student's t at 97.5 % follows the table and tends to the normal quantile",
          "[compare][replicates]") {
  CHECK(studentT975(1) == Approx(12.706));
  CHECK(studentT975(2.9) == Approx(4.303));  // fractional dof rounded down (GUM G.4.1)
  CHECK(studentT975(30) == Approx(2.042));
  CHECK(studentT975(60) == Approx(2.000).margin(0.002));   // table: 2.000
  CHECK(studentT975(120) == Approx(1.980).margin(0.002));  // table: 1.980
  CHECK(studentT975(std::numeric_limits<double>::infinity()) == Approx(1.96));
  CHECK(studentT975(0.5) == Approx(12.706));
  CHECK_THROWS_AS(studentT975(0), Error);
}

TEST_CASE("bands of profiles and signals: mean, standard deviation, min and max",
          "[compare][replicates]") {
  // Two cones of 20 and 30 mm (30 deg flanks), the second off-centre by 7 mm: centred, the mean
  // is a 25 mm cone (where both flanks are straight), the spread |h1 - h2| / sqrt(2).
  PileProfile mean;
  const ReplicateBand b =
      profileBand({cone(20 * mm, 30 * deg, 0), cone(30 * mm, 30 * deg, 7 * mm)}, mean);
  REQUIRE(b.replicates == 2);
  REQUIRE(b.x.size() > 150);
  const auto apex = std::min_element(b.x.begin(), b.x.end(),
                                     [](double a, double c) { return std::abs(a) < std::abs(c); });
  const size_t i = static_cast<size_t>(apex - b.x.begin());
  CHECK(b.mean[i] == Approx(25 * mm).margin(0.6 * mm));
  CHECK(b.low[i] == Approx(20 * mm).margin(0.6 * mm));
  CHECK(b.high[i] == Approx(30 * mm).margin(0.6 * mm));
  CHECK(b.spread[i] == Approx(10 * mm / std::sqrt(2.0)).margin(0.1 * mm));
  REQUIRE(b.spreadAt(b.x[i]));
  CHECK(*b.spreadAt(b.x[i]) == Approx(b.spread[i]));
  CHECK_FALSE(b.spreadAt(1.0));  // 1 m: off the grid
  CHECK(mean.size() == b.x.size());
  // Signals: the second ends early and holds its last value.
  const TimeSeries f1{"f", "N", {0, 1, 2, 3}, {0, 2, 4, 6}};
  const TimeSeries f2{"f", "N", {0, 1, 2}, {0, 4, 6}};
  const ReplicateBand c = curveBand({f1, f2});
  REQUIRE(c.x.size() == 4);
  CHECK(c.mean[1] == Approx(3));
  CHECK(c.mean[3] == Approx(6));  // 6 and the held 6
  CHECK(c.spread[1] == Approx(std::sqrt(2.0)));
  CHECK(c.low[2] == Approx(4));
  CHECK(c.high[2] == Approx(6));
}

TEST_CASE("a difference inside the replicates' scatter passes, one far beyond it fails",
          "[compare][replicates]") {
  const Observables exp = pileSide(40 * mm, 31 * deg, 30 * deg);
  // Three seeds: left flank 30, 32, 34 deg (sim - exp: -1, 1, 3 deg), right 30, 30.5, 31.
  const std::vector<Observables> reps = {pileSide(38 * mm, 30 * deg, 30 * deg, 1 * mm),
                                         pileSide(40 * mm, 32 * deg, 30.5 * deg, -2 * mm),
                                         pileSide(42 * mm, 34 * deg, 31 * deg)};
  // One replicate alone: the third is 3 deg off, beyond the 2 deg tolerance.
  const Comparison one = compareReplicates(exp, {reps[2]});
  CHECK(one.replicates == 1);
  CHECK_FALSE(metric(one, "angle_left_difference_deg").replicates);
  CHECK(metric(one, "angle_left_difference_deg").verdict == Verdict::fail);

  const Comparison c = compareReplicates(exp, reps);
  CHECK(c.replicates == 3);
  const Metric& left = metric(c, "angle_left_difference_deg");
  REQUIRE(left.replicates);
  const ReplicateSpread& s = left.replicates->spread;
  CHECK(left.value == Approx(1 * deg));
  CHECK(s.spread == Approx(2 * deg));
  // u_c^2 = 0.5^2 (the experiment's; the simulation's mean 0.5) ... in quadrature with s^2 4/3.
  const double u_meas = std::hypot(0.5, 0.5) * deg;
  CHECK(s.measurement_uncertainty == Approx(u_meas));
  CHECK(s.combined_uncertainty == Approx(std::sqrt(u_meas * u_meas + 4 * deg * deg * 4 / 3)));
  CHECK(s.coverage_factor == Approx(4.303));  // nu = 2 * (5.8333 / 5.3333)^2 = 2.39
  CHECK(left.replicates->values.size() == 3);
  CHECK(left.replicates->values[2] == Approx(3 * deg));
  CHECK(*verdictThreshold(left) == Approx(s.expanded_uncertainty()));
  CHECK(left.verdict == Verdict::pass);
  REQUIRE(left.simulation);
  CHECK(*left.simulation == Approx(32 * deg));
  // The height: -5 %, 0, +5 % -> mean 0, s 5 %.
  const Metric& height = metric(c, "pile_height_error_rel");
  CHECK(height.value == Approx(0).margin(1e-12));
  CHECK(height.replicates->spread.spread == Approx(0.05));
  // The profile: the mean profile against the experiment's (both 40 mm cones when centred, but
  // at the foot, 66-73 mm out, where the 38 mm cone has ended: there the mean is up to 1.3 mm
  // above; 14 of 145 points, an RMSE of about 0.12 mm), its spread from the band.
  REQUIRE(c.pile_band);
  const Metric& rmse = metric(c, "profile_rmse_mm");
  REQUIRE(rmse.replicates);
  CHECK(rmse.value < 0.2 * mm);
  CHECK(rmse.replicates->spread.spread > 1 * mm);  // 2 mm apart in height
  CHECK(rmse.replicates->spread.spread < 2.1 * mm);
  CHECK(rmse.replicates->spread.mean > 1 * mm);  // each replicate's own RMSE

  // Far beyond the scatter: the flanks 10 deg steeper in every seed.
  std::vector<Observables> steep = reps;
  for (Observables& r : steep) {
    r.pile->angle_left->value += 10 * deg;
    r.pile->angle_right->value += 10 * deg;
  }
  const Comparison f = compareReplicates(exp, steep);
  const Metric& l = metric(f, "angle_left_difference_deg");
  CHECK(l.value == Approx(11 * deg));
  CHECK(l.verdict == Verdict::fail);
  CHECK(metric(f, "angle_right_difference_deg").verdict == Verdict::fail);
  CHECK(std::abs(l.replicates->spread.normalised_residual) > l.replicates->spread.coverage_factor);
  // The recording's verdict is family-wise: the three seeds pass it, the steep flanks fail it.
  REQUIRE(c.family);
  CHECK(c.family->judged == c.count(Verdict::pass) + c.count(Verdict::fail));
  CHECK(c.passed());
  REQUIRE(f.family);
  CHECK_FALSE(f.passed());
  CHECK(f.family->outside.size() >= 1);  // with 3 seeds k_fw is wide (nu ~ 2): the left flank is within
  CHECK_FALSE(one.family);
  const std::string html = reportHtml(f);
  CHECK(html.find("id='family-verdict'") != std::string::npos);
  CHECK(html.find("<b>inconsistent</b>") != std::string::npos);
  CHECK(metricsJson(f)["family_verdict"]["passed"] == false);
  CHECK(metricsJson(one)["family_verdict"].is_null());
  CHECK_THROWS_AS(compareReplicates(exp, {}), Error);
}
