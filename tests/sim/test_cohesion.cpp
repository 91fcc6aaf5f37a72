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

namespace {

// A simple-cubic stack of 3 x 3 columns of 3 spheres between two plates, all of one material
// with linear cohesion, pulled apart slowly by the top plate. Returns the peak tensile stress
// [Pa] on the plate: peak pull / (columns x d^2).
double pulledStackStrength(double Ce) {
  SimulationDef d;
  d.dt = 1e-6;
  d.end_time = 1;
  d.gravity = {0, 0, 0};
  d.domain_min = {-0.05, -0.05, -0.05};
  d.domain_max = {0.05, 0.05, 0.05};
  d.rolling_model = RollingModelKind::none;
  d.cohesion_model = CohesionModelKind::linear;
  d.materials = {{"coal", kE, kNu, kDensity}};
  InteractionDef i{"coal", "coal", 0.5, 0, 0.3};
  i.cohesion_energy_density = Ce;
  d.interactions = {i};
  const double D = 2 * kRadius;
  // Start every bond at its equilibrium overlap, a h = b h^1.5 -> h = (a/b)^2: with the plates
  // (Hertz R* = R) h0, between spheres (R* = R/2, b smaller by sqrt 2) 2 h0.
  const double E_star = effectiveYoungsModulus(kE, kNu, kE, kNu);
  const double a = Ce * 2 * std::numbers::pi * kRadius, b = 4.0 / 3.0 * E_star * std::sqrt(kRadius);
  const double h0 = (a / b) * (a / b);
  for (int ix = 0; ix < 3; ++ix)
    for (int iy = 0; iy < 3; ++iy)
      for (int iz = 0; iz < 3; ++iz)
        d.spheres.push_back({"coal", {ix * D, iy * D, kRadius - h0 + iz * (D - 2 * h0)}, kRadius, {}, {}, false});
  WallDef bottom;
  bottom.name = "bottom";
  bottom.material = "coal";
  bottom.normal = {0, 0, 1};
  WallDef top = bottom;
  top.name = "top";
  top.point = {0, 0, 3 * D - 6 * h0};
  top.normal = {0, 0, -1};
  // Pulled up slowly (a quasi-static test): the bonds open over ~h0 in ~20 ms, so damping
  // forces stay a few per cent of the bond strength.
  top.motion = {{0.005, 1, {0, 0, h0 / 0.02}, {}, {}}};
  d.walls = {bottom, top};
  d.wall_force_sampling = WallForceSampling::sample;
  d.wall_record_interval = d.dt;
  Simulation s(d);
  s.run(0.085);
  double peak = 0;
  // The bonds pull the top plate down (towards the stack): the force on it is -z.
  const auto& top_force = s.wallForces()[1];
  for (size_t k = 0; k < top_force.time.size(); ++k)
    if (top_force.time[k] > 0.005) peak = std::max(peak, -top_force.force[k].z);
  return peak / (9 * D * D);
}

}  // namespace

TEST_CASE("tensile strength of a cohesive packing rises with C_e as Rumpf predicts", "[sim][cohesion]") {
  // Rumpf (seed Eq. 3): sigma = (1 - eps)/eps * F / d^2 with F the pull-off force of one bond.
  // For linear cohesion against Hertz, the net attraction a h - b h^1.5 (a = C_e 2 pi R,
  // b = 4/3 E* sqrt(R*)) peaks at F = 4 a^3 / (27 b^2). The plate bonds (R* = R) are the
  // weakest links of each column (between spheres R* = R/2 gives twice the strength). A simple-cubic stack has eps = 1 - pi/6
  // and exactly one bond per column of cross-section d^2, so its strength is F/d^2, Rumpf's
  // estimate times eps/(1 - eps) = 0.91.
  const double E_star = effectiveYoungsModulus(kE, kNu, kE, kNu);
  const double b = 4.0 / 3.0 * E_star * std::sqrt(kRadius);
  const double eps = 1 - std::numbers::pi / 6, D = 2 * kRadius;
  double previous = 0;
  for (double Ce : {1e6, 1.5e6, 2e6}) {
    const double a = Ce * 2 * std::numbers::pi * kRadius;
    const double bond = 4 * a * a * a / (27 * b * b);
    const double rumpf = rumpfTensileStrength(bond, eps, D);
    const double measured = pulledStackStrength(Ce);
    INFO("C_e " << Ce << ": measured " << measured << " Pa, Rumpf " << rumpf << " Pa");
    CHECK(measured > previous);  // rises with C_e
    CHECK(measured / rumpf == Approx(eps / (1 - eps)).epsilon(0.08));
    previous = measured;
  }
}
