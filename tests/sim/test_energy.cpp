// Energy conservation of an elastic gas: CoR 1, mu_s 0, mu_r 0, no rolling model, gravity off,
// a few hundred spheres in a box of plane walls, 1e5 steps. With no damping and no friction the
// only energy besides the kinetic one is the elastic energy stored in the contacts open at the
// moment, U = 8/15 E* sqrt(R*) delta^(5/2) per contact (the integral of the Hertz force). The
// total K + U must stay within 0.1 % of its initial value (velocity Verlet has no drift); the
// kinetic energy alone within 0.1 % plus what the open contacts hold.
#include <catch2/catch.hpp>

#include <cmath>

#include "sim_test_util.h"

using namespace gt_test;

namespace {

// Elastic energy [J] held in the contacts of the current configuration.
double contactEnergy(const Simulation& s, double E_pp, double E_pw) {
  const auto& p = s.particles();
  double u = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    for (size_t j = i + 1; j < p.size(); ++j) {
      const double d = p.radius[i] + p.radius[j] - norm(p.position[i] - p.position[j]);
      if (d <= 0) continue;
      const double R_star = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      u += 8.0 / 15.0 * E_pp * std::sqrt(R_star) * std::pow(d, 2.5);
    }
    for (const auto& w : s.walls()) {
      const double d = p.radius[i] - dot(p.position[i] - w.def.point, w.def.normal);
      if (d > 0) u += 8.0 / 15.0 * E_pw * std::sqrt(p.radius[i]) * std::pow(d, 2.5);
    }
  }
  return u;
}

}  // namespace

TEST_CASE("an elastic frictionless gas in a box conserves energy over 1e5 steps",
          "[sim][verify][energy][slow]") {
  const double L = 0.1;
  SimulationDef d = baseDef(1e-5);
  d.end_time = 1.0;
  d.rolling_model = RollingModelKind::none;
  d.materials = {softMaterial()};
  d.interactions = {interaction("soft", "soft", 0.0, 0.0, 1.0)};
  LatticeFillDef fill;
  fill.material = "soft";
  fill.count = 300;
  fill.size.kind = SizeDistributionDef::Kind::uniform;
  fill.size.min_radius = 2e-3;
  fill.size.max_radius = 3e-3;
  fill.region_min = {0.004, 0.004, 0.004};
  fill.region_max = {L - 0.004, L - 0.004, L - 0.004};
  fill.spacing_factor = 2.0;
  fill.velocity_jitter = 0.5;
  d.fills = {fill};
  d.domain_min = {-0.01, -0.01, -0.01};
  d.domain_max = {L + 0.01, L + 0.01, L + 0.01};
  d.walls = {plane("x0", "soft", {0, 0, 0}, {1, 0, 0}), plane("x1", "soft", {L, 0, 0}, {-1, 0, 0}),
             plane("y0", "soft", {0, 0, 0}, {0, 1, 0}), plane("y1", "soft", {0, L, 0}, {0, -1, 0}),
             plane("z0", "soft", {0, 0, 0}, {0, 0, 1}), plane("z1", "soft", {0, 0, L}, {0, 0, -1})};
  Simulation s(d);
  const MaterialDef m = softMaterial();
  const double E_star = 1 / (2 * (1 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus);
  const double K0 = s.kineticEnergy();
  const double E0 = K0 + contactEnergy(s, E_star, E_star);
  REQUIRE(K0 > 0);
  double worst_total = 0, worst_kinetic_excess = 0, max_u = 0;
  long collisions_seen = 0;
  for (int block = 0; block < 100; ++block) {
    for (int k = 0; k < 1000; ++k) s.step();
    const double K = s.kineticEnergy();
    const double U = contactEnergy(s, E_star, E_star);
    max_u = std::max(max_u, U);
    if (U > 0) ++collisions_seen;
    worst_total = std::max(worst_total, std::abs(K + U - E0) / E0);
    worst_kinetic_excess = std::max(worst_kinetic_excess, std::max(0.0, std::abs(K - K0) - U) / K0);
  }
  INFO("after " << s.stepCount() << " steps: worst |E - E0|/E0 " << worst_total
                << ", worst |K - K0|/K0 beyond the stored energy " << worst_kinetic_excess
                << ", largest stored fraction " << max_u / E0 << ", samples with open contacts "
                << collisions_seen << ", neighbour-list builds " << s.neighbors().builds);
  GT_REPORT("energy: worst |E - E0|/E0 " << worst_total << ", kinetic beyond stored " << worst_kinetic_excess
                                        << ", largest stored fraction " << max_u / E0);
  CHECK(s.stepCount() == 100000);
  CHECK(worst_total < 1e-3);
  CHECK(worst_kinetic_excess < 1e-3);
  // The gas did collide (the test is not vacuous): the velocities were reshuffled.
  CHECK(collisions_seen > 10);
}
