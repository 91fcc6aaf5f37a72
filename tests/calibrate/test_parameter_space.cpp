#include <catch2/catch.hpp>
#include <cmath>

#include "../input_error_of.h"
#include "graintwin/calibrate/parameter_space.h"

using namespace graintwin;
using namespace graintwin::calibrate;
using graintwin::testing::inputErrorOf;

TEST_CASE("ParameterSpace maps linear and log parameters to the unit cube and back",
          "[calibrate]") {
  const ParameterSpace space({{"particle_particle.rolling_friction", 0.01, 0.4, Scale::linear},
                              {"cohesion_energy_density_j_m3", 1e3, 1e5, Scale::log}});
  REQUIRE(space.dimension() == 2);
  CHECK(space.indexOf("cohesion_energy_density_j_m3") == 1);
  CHECK(space.indexOf("nope") == -1);
  Eigen::VectorXd x(2);
  x << 0.205, 1e4;
  const Eigen::VectorXd u = space.toUnit(x);
  CHECK(u[0] == Approx(0.5));
  CHECK(u[1] == Approx(0.5));  // the geometric middle of 1e3..1e5
  const Eigen::VectorXd back = space.fromUnit(u);
  CHECK(back[0] == Approx(0.205).epsilon(1e-12));
  CHECK(back[1] == Approx(1e4).epsilon(1e-12));
  CHECK(space.fromUnit(1, 0.0) == Approx(1e3));
  CHECK(space.fromUnit(1, 1.0) == Approx(1e5));
  CHECK(space.fromUnit(0, 1.7) == Approx(0.4));            // clamped
  CHECK(space.toUnit(0, 0.01 + 3 * 0.39) == Approx(3.0));  // outside maps outside
}

TEST_CASE("ParameterSpace rejects bad ranges naming the parameter", "[calibrate]") {
  auto reversed = inputErrorOf([] { ParameterSpace({{"a.b", 0.5, 0.1, Scale::linear}}); });
  CHECK(reversed.location().key == "a.b");
  CHECK_THAT(reversed.detail(), Catch::Contains("LO < HI"));
  auto empty = inputErrorOf([] { ParameterSpace({{"a.c", 0.5, 0.5, Scale::linear}}); });
  CHECK(empty.location().key == "a.c");
  auto logZero = inputErrorOf([] { ParameterSpace({{"a.d", 0.0, 1.0, Scale::log}}); });
  CHECK(logZero.location().key == "a.d");
  CHECK_THAT(logZero.detail(), Catch::Contains("positive lower bound"));
  auto nan = inputErrorOf([] { ParameterSpace({{"a.e", 0.0, std::nan(""), Scale::linear}}); });
  CHECK(nan.location().key == "a.e");
  auto twice = inputErrorOf([] {
    ParameterSpace({{"a.f", 0.0, 1.0, Scale::linear}, {"a.f", 0.0, 2.0, Scale::linear}});
  });
  CHECK_THAT(twice.detail(), Catch::Contains("twice"));
  inputErrorOf([] { ParameterSpace(std::vector<Parameter>{}); });
}
