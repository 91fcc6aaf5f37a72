// Time-step guidance (Rayleigh and Hertz times), refusal of an unsafe dt, and blow-ups that
// stop the run with an error naming the particle and the step.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "graintwin/core/error.h"
#include "sim_test_util.h"

using namespace gt_test;

TEST_CASE("rayleighTime and hertzCollisionTime against hand-computed values", "[sim][timestep]") {
  // T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu)):
  // R 2.5 mm, rho 1430, E 1e7, nu 0.35: G = 3.7037e6 Pa, T_R = 1.65287e-4 s.
  CHECK(rayleighTime(2.5e-3, 1430, 1e7, 0.35) == Approx(1.6528726764e-4).epsilon(1e-9));
  // Glass, R 1 mm: T_R = 1.01635e-6 s.
  CHECK(rayleighTime(1e-3, 2500, 7e10, 0.22) == Approx(1.0163457233e-6).epsilon(1e-9));
  // t_c = 2.87 (m*^2 / (R* E*^2 v))^0.2: m* 1e-4 kg, R* 1 mm, E* 5e6 Pa, v 2 m/s: 5.22502e-4 s.
  CHECK(hertzCollisionTime(1e-4, 1e-3, 5e6, 2.0) == Approx(5.225019263e-4).epsilon(1e-9));
  // Faster impacts are shorter: t_c ~ v^-1/5.
  CHECK(hertzCollisionTime(1e-4, 1e-3, 5e6, 64.0) == Approx(5.225019263e-4 / 2).epsilon(1e-9));
}

namespace {

SimulationDef oneSphere(double dt) {
  SimulationDef d = baseDef(dt);
  d.materials = {softMaterial()};
  d.interactions = {interaction("soft", "soft", 0.5, 0.1, 0.5)};
  d.spheres = {sphere("soft", {0, 0, 0.01}, 2.5e-3)};
  d.walls = {plane("floor", "soft", {0, 0, 0}, {0, 0, 1})};
  d.expected_impact_speed = 1.0;
  return d;
}

}  // namespace

TEST_CASE("adviseTimeStep flags an unsafe dt and Simulation refuses it naming simulation.dt_s",
          "[sim][timestep]") {
  const double T_R = rayleighTime(2.5e-3, 1430, 1e7, 0.35);
  SECTION("a safe dt") {
    const TimeStepAdvice a = adviseTimeStep(oneSphere(1e-5));
    CHECK(a.rayleigh_time == Approx(T_R));
    CHECK_FALSE(a.unsafe);
    CHECK(a.warnings.empty());
    CHECK(a.suggested_dt <= 0.2 * T_R * (1 + 1e-12));
    CHECK(a.suggested_dt <= a.collision_time / 50 * (1 + 1e-12));
    CHECK_NOTHROW(Simulation(oneSphere(1e-5)));
  }
  SECTION("between 30 % and 100 % of the Rayleigh time: a warning, not refused") {
    SimulationDef d = oneSphere(0.5 * T_R);
    d.expected_impact_speed = 1e-4;  // slow impacts: the Hertz time is long (31 steps)
    const TimeStepAdvice a = adviseTimeStep(d);
    CHECK_FALSE(a.unsafe);
    REQUIRE(a.warnings.size() == 1);
    CHECK(a.warnings[0].find("Rayleigh") != std::string::npos);
    CHECK_NOTHROW(Simulation(d));
  }
  SECTION("fewer than 10 steps per Hertz collision: unsafe and refused") {
    // At 1 m/s the Hertz time 2.87 (m*^2/(R* E*^2 v))^0.2 is 4.62e-4 s sphere-plane (m, R) and
    // 4.02e-4 s sphere-sphere (m/2, R/2): dt = 0.5 T_R = 8.3e-5 s resolves it with 4.9 steps.
    const SimulationDef d = oneSphere(0.5 * T_R);
    const TimeStepAdvice a = adviseTimeStep(d);
    CHECK(a.collision_time == Approx(4.0206e-4).epsilon(0.001));
    CHECK(a.unsafe);
    bool thrown = false;
    try {
      Simulation s(d);
    } catch (const InputError& e) {
      thrown = true;
      CHECK(e.location().key == "simulation.dt_s");
    }
    CHECK(thrown);
  }
  SECTION("above the Rayleigh time: unsafe and refused") {
    const SimulationDef d = oneSphere(1.2 * T_R);
    CHECK(adviseTimeStep(d).unsafe);
    bool thrown = false;
    try {
      Simulation s(d);
    } catch (const InputError& e) {
      thrown = true;
      CHECK(e.location().key == "simulation.dt_s");
      CHECK(std::string(e.what()).find("simulation.dt_s") != std::string::npos);
      CHECK(std::string(e.what()).find("unsafe") != std::string::npos);
    }
    CHECK(thrown);
    // allow_unsafe_dt accepts it (a warning only).
    SimulationDef allowed = d;
    allowed.allow_unsafe_dt = true;
    CHECK_NOTHROW(Simulation(allowed));
  }
  SECTION("dt <= 0 is refused as out of range") {
    bool thrown = false;
    try {
      Simulation s(oneSphere(0.0));
    } catch (const InputError& e) {
      thrown = true;
      CHECK(e.location().key == "simulation.dt_s");
    }
    CHECK(thrown);
  }
}

TEST_CASE("a particle leaving the domain stops the run naming the particle id and the step",
          "[sim][timestep]") {
  SimulationDef d = baseDef(1e-5);
  d.materials = {softMaterial()};
  d.interactions = {interaction("soft", "soft", 0.5, 0.1, 0.5)};
  d.domain_min = {-0.1, -0.1, -0.1};
  d.domain_max = {0.1, 0.1, 0.1};
  // Four spheres; id 2 flies out through x = 0.1 at 1 m/s.
  d.spheres = {sphere("soft", {0, 0, 0}, 2.5e-3), sphere("soft", {0.02, 0, 0}, 2.5e-3),
               sphere("soft", {0.09, 0.05, 0}, 2.5e-3, {1, 0, 0}), sphere("soft", {-0.05, 0, 0}, 2.5e-3)};
  // The first step at which x = 0.09 + k dt v exceeds 0.1, replaying the drift's arithmetic.
  std::int64_t expected = 0;
  for (double x = 0.09; x <= 0.1; ++expected) x = x + 1e-5 * 1.0;
  Simulation s(d);
  std::string message;
  try {
    for (int k = 0; k < 5000; ++k) s.step();
  } catch (const SimulationError& e) {
    message = e.what();
  }
  INFO(message);
  REQUIRE_FALSE(message.empty());
  CHECK(message.find("particle 2 ") != std::string::npos);
  CHECK(message.find("step " + std::to_string(expected) + " ") != std::string::npos);
  CHECK(message.find("left the domain") != std::string::npos);
  CHECK(s.stepCount() == expected - 1);
}

TEST_CASE("a NaN stops the run naming the particle id and the step", "[sim][timestep]") {
  SimulationDef d = baseDef(1e-5);
  d.materials = {softMaterial()};
  d.interactions = {interaction("soft", "soft", 0.5, 0.1, 0.5)};
  d.spheres = {sphere("soft", {0, 0, 0}, 2.5e-3), sphere("soft", {0.02, 0, 0}, 2.5e-3),
               sphere("soft", {0.04, 0, 0}, 2.5e-3)};
  Simulation s(d);
  for (int k = 0; k < 10; ++k) s.step();
  s.mutableParticles().velocity[indexOf(s, 1)].y = std::numeric_limits<double>::quiet_NaN();
  std::string message;
  try {
    s.step();
  } catch (const SimulationError& e) {
    message = e.what();
  }
  INFO(message);
  REQUIRE_FALSE(message.empty());
  CHECK(message.find("particle 1 ") != std::string::npos);
  CHECK(message.find("step 11 ") != std::string::npos);
  CHECK(message.find("not finite") != std::string::npos);
}
