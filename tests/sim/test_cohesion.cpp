// Cohesion: EDEM linear cohesion and the Willett capillary bridge, against force balances and
// closed forms computed here independently of the engine.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "graintwin/sim/contact/capillary_willett.h"
#include "graintwin/sim/contact/cohesion_linear.h"
#include "graintwin/sim/contact/hertz_mindlin.h"
#include "graintwin/sim/simulation.h"

using namespace graintwin;
using namespace graintwin::sim;

namespace {

constexpr double kRadius = 2.5e-3;
constexpr double kDensity = 1430;
// The seed's estimated modulus: with a modulus reduced to 1e7 Pa the linear cohesion force
// (linear in the overlap) beats Hertz (overlap^1.5) up to overlaps larger than the sphere at
// C_e ~ 1e6 J/m^3, and spheres sink into each other; C_e must be scaled with the modulus.
constexpr double kE = 2.43e9, kNu = 0.35;

// One sphere resting on a floor plane (touching, at rest), with the given cohesion model.
SimulationDef sphereOnFloor(CohesionModelKind model, const InteractionDef& wall_interaction,
                            double gravity, double start_height) {
  SimulationDef d;
  d.dt = 5e-7;
  d.end_time = 1;
  d.gravity = {0, 0, -gravity};
  d.domain_min = {-0.05, -0.05, -0.05};
  d.domain_max = {0.05, 0.05, 0.05};
  d.rolling_model = RollingModelKind::none;
  d.cohesion_model = model;
  d.materials = {{"grain", kE, kNu, kDensity}, {"plate", kE, kNu, 7800}};
  d.interactions = {{"grain", "grain", 0.5, 0, 0.5}, wall_interaction};
  d.interactions[0].surface_tension = 0;  // no bridges between grains here
  d.spheres.push_back({"grain", {0, 0, start_height}, kRadius, {}, {}, false});
  WallDef floor;
  floor.name = "floor";
  floor.material = "plate";
  floor.type = WallType::plane;
  floor.point = {0, 0, 0};
  floor.normal = {0, 0, 1};
  d.walls.push_back(floor);
  return d;
}

double sphereMass() { return kDensity * 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3); }

// Overlap at which Hertz balances `load(delta)`, by bisection.
template <class Load>
double balanceOverlap(double E_star, double R, Load load) {
  double lo = 0, hi = 0.2 * R;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (hertzNormalForce(E_star, R, mid) > load(mid) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("linear cohesion force and Rumpf's estimate invert each other", "[sim][cohesion]") {
  // F = C_e pi r^2 with r^2 = 2 R h (seed Eqs. 1-2).
  const double Ce = 3e6, R = 2.5e-3, h = 1e-7;
  CHECK(linearCohesionForce(Ce, R, h) == Approx(Ce * std::numbers::pi * 2 * R * h));
  // Rumpf (seed Eq. 3) with d = 5 mm, h = 0.1 um, voidage 0.45: back and forth.
  const double sigma = rumpfTensileStrength(linearCohesionForce(Ce, 2.5e-3, h), 0.45, 5e-3);
  CHECK(cohesionEnergyFromTensileStrength(sigma, 0.45, 5e-3, h) == Approx(Ce));
  // Seed Fig. 4 order of magnitude: ~1 kPa tensile strength needs C_e of order 1e6 J/m^3.
  const double Ce_1kPa = cohesionEnergyFromTensileStrength(1e3, 0.45, 5e-3, 1e-7);
  CHECK(Ce_1kPa > 1e5);
  CHECK(Ce_1kPa < 1e8);
}

TEST_CASE("a sphere with linear cohesion sits at the force-balance overlap", "[sim][cohesion]") {
  const double Ce = 5e6;
  InteractionDef wall{"grain", "plate", 0.5, 0, 0.3};
  wall.cohesion_energy_density = Ce;
  const double g = 9.81;
  Simulation s(sphereOnFloor(CohesionModelKind::linear, wall, g, kRadius * 0.999));
  s.run(0.01);
  const double E_star = effectiveYoungsModulus(kE, kNu, kE, kNu);
  const double m = sphereMass();
  // Hertz = weight + cohesion (R = particle radius at a wall).
  const double expected = balanceOverlap(E_star, kRadius, [&](double delta) {
    return m * g + linearCohesionForce(Ce, kRadius, delta);
  });
  const double overlap = kRadius - s.particles().position[0].z;
  CHECK(overlap == Approx(expected).epsilon(0.01));
  // Without cohesion the overlap is smaller: the cohesive pull is real.
  const double dry = balanceOverlap(E_star, kRadius, [&](double) { return m * g; });
  CHECK(expected > 1.5 * dry);
}

TEST_CASE("capillary bridge: closed form at contact, over the gap, and rupture distance",
          "[sim][cohesion]") {
  const double gamma = 0.072, theta = 0.2, R = 2.5e-3, V = 1e-10;
  CHECK(capillaryBridgeForce(gamma, theta, R, V, 0.0) ==
        Approx(2 * std::numbers::pi * R * gamma * std::cos(theta)));
  const double S = 1e-5, s_hat = S * std::sqrt(R / V);
  CHECK(capillaryBridgeForce(gamma, theta, R, V, S) ==
        Approx(2 * std::numbers::pi * R * gamma * std::cos(theta) / (1 + 1.05 * s_hat + 2.5 * s_hat * s_hat)));
  CHECK(capillaryRuptureDistance(theta, V) == Approx((1 + theta / 2) * std::cbrt(V)));
  // Moisture: 10 % wb, solid 1430, water 1000, 6 bridges: liquid volume per solid volume.
  CHECK(bridgeVolumeFromMoisture(1e-9, 1e-9, 1430, 1000, 0.1, 6) ==
        Approx(2e-9 * 1.43 * (0.1 / 0.9) / 6));
}

TEST_CASE("a capillary bridge holds a sphere against a plate and ruptures at S_c", "[sim][cohesion]") {
  const double gamma = 0.072, theta = 0.0, V = 2e-10;
  InteractionDef wall{"grain", "plate", 0.5, 0, 0.3};
  wall.surface_tension = gamma;
  wall.contact_angle = theta;
  wall.bridge_volume = V;
  // No gravity: at rest the bridge pull 4 pi R gamma cos(theta) (R = 2 R_i at a wall)
  // balances the Hertz repulsion.
  SimulationDef def = sphereOnFloor(CohesionModelKind::capillary, wall, 0.0, kRadius * 0.9999);
  Simulation s(def);
  s.run(0.01);
  const double pull = capillaryBridgeForce(gamma, theta, 2 * kRadius, V, 0.0);
  CHECK(pull == Approx(4 * std::numbers::pi * kRadius * gamma));
  const double E_star = effectiveYoungsModulus(kE, kNu, kE, 0.35);
  const double expected = balanceOverlap(E_star, kRadius, [&](double) { return pull; });
  CHECK(kRadius - s.particles().position[0].z == Approx(expected).epsilon(0.01));

  // Pulled away fast: the bridge decelerates the sphere until the gap reaches S_c, then lets go.
  const double rupture = capillaryRuptureDistance(theta, V);
  SimulationDef away = def;
  away.spheres[0].position.z = s.particles().position[0].z;
  away.spheres[0].velocity = {0, 0, 0.5};
  Simulation t(away);
  double last_gap = -1, gap_at_release = -1;
  for (int k = 0; k < 20000 && gap_at_release < 0; ++k) {
    t.step();
    const double gap = t.particles().position[0].z - kRadius;
    const Vec3 f = t.particles().force[0];
    if (gap > 0 && std::abs(f.z) == 0) gap_at_release = gap;
    last_gap = gap;
  }
  REQUIRE(gap_at_release > 0);
  const double travel_per_step = 0.5 * away.dt;
  CHECK(gap_at_release == Approx(rupture).margin(2 * travel_per_step));
  CHECK(last_gap > rupture);
}
