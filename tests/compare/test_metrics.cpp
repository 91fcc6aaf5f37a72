// Metrics against independent hand computations: offset profiles, cones of known angles,
// relative errors with propagated uncertainties, force NRMSE; profile alignment by the axis.
#include <catch2/catch.hpp>

#include <cmath>

#include "graintwin/compare/metrics.h"
#include "graintwin/compare/profile_alignment.h"
#include "graintwin/core/error.h"
#include "graintwin/core/units.h"

using namespace graintwin;
using namespace graintwin::compare;

namespace {

constexpr double mm = units::mm, deg = units::deg;

// A pile of height H with flank angles a_left, a_right and its apex at x = c, on a 1 mm grid
// from x0 to x1 (all m, rad).
PileProfile cone(double H, double a_left, double a_right, double c, double x0, double x1) {
  PileProfile p;
  const long k0 = std::lround(x0 / mm), k1 = std::lround(x1 / mm);
  for (long k = k0; k <= k1; ++k) {
    const double x = static_cast<double>(k) * mm;
    const double h = x < c ? H - (c - x) * std::tan(a_left) : H - (x - c) * std::tan(a_right);
    p.x.push_back(x);
    p.h.push_back(std::max(0.0, h));
  }
  return p;
}

const Metric* find(const std::vector<Metric>& ms, const std::string& key) {
  for (const Metric& m : ms)
    if (m.key == key) return &m;
  return nullptr;
}

}  // namespace

TEST_CASE("profiles offset by a constant: RMSE and max deviation equal the offset",
          "[compare][metrics]") {
  const PileProfile e = cone(50 * mm, 30 * deg, 30 * deg, 0, -150 * mm, 150 * mm);
  PileProfile s = e;
  for (double& x : s.x) x += 37 * mm;  // another frame: the pile axis finds it
  for (double& h : s.h) h += 1.5 * mm;
  const ProfileAlignment a = alignProfiles(e, s);
  REQUIRE(a.valid);
  CHECK(a.experiment_axis == Approx(0).margin(1e-9));
  CHECK(a.simulation_axis == Approx(37 * mm));
  CHECK(a.x.size() == e.size());  // sim has material everywhere: the whole grid is support
  const Metric rmse = profileRmse(a, 0.2 * mm, 0.0, 2 * mm);
  CHECK(rmse.value == Approx(1.5 * mm));
  CHECK(rmse.value * rmse.scale == Approx(1.5));  // displayed in mm
  CHECK(rmse.verdict == Verdict::pass);
  CHECK(*rmse.uncertainty == Approx(0.2 * mm));
  const Metric max = profileMaxDeviation(a, 0, 0, 1 * mm);
  CHECK(max.value == Approx(1.5 * mm));
  CHECK(max.verdict == Verdict::fail);
}

TEST_CASE("profile support leaves out floor that is empty on both sides", "[compare][metrics]") {
  // A narrow and a wide pile on a wide grid: the support is where the wide one has material.
  const PileProfile e = cone(20 * mm, 45 * deg, 45 * deg, 0, -100 * mm, 100 * mm);  // 40 mm base
  const PileProfile s = cone(20 * mm, std::atan(0.5), std::atan(0.5), 0, -100 * mm,
                             100 * mm);  // tan = 1/2: 80 mm base
  const ProfileAlignment a = alignProfiles(e, s);
  REQUIRE(a.valid);
  CHECK(a.x.size() == 79);  // |x| < 40 mm on a 1 mm grid
  // Hand computation: h_s - h_e = |x| / 2 for |x| <= 20 mm, 20 - |x|/2 for 20 < |x| < 40 mm.
  double sum = 0;
  for (int k = -39; k <= 39; ++k) {
    const double x = std::abs(k);
    const double d = x <= 20 ? x / 2 : 20 - x / 2;
    sum += d * d;
  }
  CHECK(profileRmse(a, 0, 0, 1).value == Approx(std::sqrt(sum / 79) * mm));
  CHECK(profileMaxDeviation(a, 0, 0, 1).value == Approx(10 * mm));
}

TEST_CASE("cones of known angles: the angle difference per flank", "[compare][metrics]") {
  Observables e, s;
  e.pile = pileDataFromProfile(cone(50 * mm, 30 * deg, 30 * deg, 5 * mm, -150 * mm, 150 * mm));
  s.pile = pileDataFromProfile(cone(50 * mm, 33 * deg, 35 * deg, -20 * mm, -150 * mm, 150 * mm));
  const Tolerances t;  // 2 deg
  const auto pile = alignProfiles(*e.pile->profile, *s.pile->profile);
  const std::vector<Metric> ms = computeMetrics(e, s, pile, std::nullopt, std::nullopt, t);
  const Metric* left = find(ms, "angle_left_difference_deg");
  const Metric* right = find(ms, "angle_right_difference_deg");
  REQUIRE(left);
  REQUIRE(right);
  CHECK(left->value / deg == Approx(3.0).margin(0.01));
  CHECK(right->value / deg == Approx(5.0).margin(0.01));
  CHECK(left->value * left->scale == Approx(3.0).margin(0.01));
  CHECK(*left->experiment / deg == Approx(30.0).margin(0.01));
  CHECK(left->verdict == Verdict::fail);
  const Metric* height = find(ms, "pile_height_error_rel");
  REQUIRE(height);
  CHECK(height->value == Approx(0).margin(1e-9));
  CHECK(height->verdict == Verdict::pass);
  CHECK(find(ms, "profile_rmse_mm"));
  CHECK_FALSE(find(ms, "bulk_density_error_rel"));  // not on either side
  CHECK_FALSE(find(ms, "column_failed_mismatch"));
  e.pile->column_failed = true;
  s.pile->column_failed = false;
  const auto with_collapse = computeMetrics(e, s, pile, std::nullopt, std::nullopt, t);
  REQUIRE(find(with_collapse, "column_failed_mismatch"));
  CHECK(find(with_collapse, "column_failed_mismatch")->value == 1);
  CHECK(find(with_collapse, "column_failed_mismatch")->verdict == Verdict::fail);
  s.pile->column_failed = true;
  CHECK(find(computeMetrics(e, s, pile, std::nullopt, std::nullopt, t), "column_failed_mismatch")
            ->verdict == Verdict::pass);
}

TEST_CASE("relative and absolute differences with propagated uncertainty", "[compare][metrics]") {
  const auto rho =
      relativeDifference("bulk_density_error_rel", "bulk density", Quantity{1500, 15.0},
                         Quantity{1560, std::nullopt}, "kg/m^3", 1, 0.05);
  REQUIRE(rho);
  CHECK(rho->value == Approx(0.04));
  CHECK(rho->value * rho->scale == Approx(4.0));  // %
  CHECK(*rho->uncertainty == Approx(1560.0 * 15 / (1500.0 * 1500)));
  CHECK(rho->verdict == Verdict::pass);
  const auto t = relativeDifference("discharge_time_error_rel", "discharge time",
                                    Quantity{2.0, 0.01}, Quantity{2.4, 0.02}, "s", 1, 0.15);
  CHECK(t->value == Approx(0.2));
  CHECK(*t->uncertainty == Approx(std::hypot(0.02 / 2.0, 2.4 * 0.01 / 4.0)));
  CHECK(t->verdict == Verdict::fail);
  const auto arr = absoluteDifference("arrival_time_offset_s", "arrival", Quantity{0.202, 0.0004},
                                      Quantity{0.195, 0.0003}, "s", 1, 0.01);
  CHECK(arr->value == Approx(-0.007));
  CHECK(*arr->uncertainty == Approx(0.0005));
  CHECK(arr->verdict == Verdict::pass);
  CHECK_FALSE(relativeDifference("x", "x", std::nullopt, Quantity{1, {}}, "", 1, 1));
  const auto zero = relativeDifference("x", "x", Quantity{0, {}}, Quantity{1, {}}, "", 1, 1);
  CHECK(zero->verdict == Verdict::not_judged);
}

TEST_CASE("force NRMSE is normalised by the experiment's range", "[compare][metrics]") {
  ForceAlignment a;
  a.base = TimeBase{0, 0.01, 101};
  for (size_t k = 0; k < a.base.count; ++k) {
    const double t = a.base.time(k);
    a.experiment_aligned.push(t, 10 * t);  // range 10 N
    a.simulation_aligned.push(t, 10 * t + (k % 2 ? 0.1 : -0.1));
  }
  const Metric m = forceNrmse(a, 0.05, 0.05);
  CHECK(m.value == Approx(0.01));
  CHECK(*m.uncertainty == Approx(0.05 / 10 / std::sqrt(202.0)));
  CHECK(m.verdict == Verdict::pass);
  CHECK(forceNrmse(a, std::nullopt, 0.005).verdict == Verdict::fail);
}

TEST_CASE("hopper metrics from the scalars both sides carry", "[compare][metrics]") {
  Observables e, s;
  e.hopper = HopperData{};
  s.hopper = HopperData{};
  e.hopper->mass_flow_rate = Quantity{0.5, 0.005};
  s.hopper->mass_flow_rate = Quantity{0.46, std::nullopt};
  e.hopper->discharge_time = Quantity{2.0, std::nullopt};
  s.hopper->discharge_time = Quantity{2.2, std::nullopt};
  e.hopper->drained_angle = Quantity{38 * deg, 0.5 * deg};
  s.hopper->drained_angle = Quantity{41 * deg, std::nullopt};
  s.hopper->arrival_time = Quantity{0.2, std::nullopt};  // one side only: no metric
  const auto ms = computeMetrics(e, s, std::nullopt, std::nullopt, std::nullopt, Tolerances{});
  REQUIRE(ms.size() == 3);
  CHECK(find(ms, "mass_flow_rate_error_rel")->value == Approx(-0.08));
  CHECK(find(ms, "mass_flow_rate_error_rel")->verdict == Verdict::pass);
  CHECK(find(ms, "discharge_time_error_rel")->verdict == Verdict::pass);  // 10 % < 15 %
  CHECK(find(ms, "drained_angle_difference_deg")->value / deg == Approx(3.0));
  CHECK(find(ms, "drained_angle_difference_deg")->verdict == Verdict::fail);
}

TEST_CASE("profile alignment refuses malformed profiles", "[compare][metrics]") {
  PileProfile bad{{0, 1, 1}, {0, 1, 0}};
  const PileProfile good{{0, 1, 2}, {0, 1, 0}};
  try {
    alignProfiles(good, bad);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.location().key == "simulation.profile");
  }
  CHECK_THROWS_AS(alignProfiles(PileProfile{{0, 1}, {0}}, good), InputError);
  // Centred, the narrow profile spans [-0.1, 0.1], between the wide one's grid points
  // -0.5 and 0.5: no common support, not valid, with a note.
  const PileProfile wide{{0, 1, 2, 3}, {0, 1, 1, 0}};
  const ProfileAlignment none = alignProfiles(wide, PileProfile{{0, 0.2}, {1, 1}});
  CHECK_FALSE(none.valid);
  CHECK_FALSE(none.note.empty());
}
