// Inputs that used to hang, crash or run with wrong physics are refused when the config is read
// or the scene is built: InputError naming the key (and, from a file, the line).
#include <catch2/catch.hpp>

#include "graintwin/sim/clump.h"
#include "graintwin/sim/config_file.h"
#include "graintwin/sim/simulation.h"
#include "graintwin/sim/size_distribution.h"
#include "output_test_util.h"

using namespace graintwin;
using Kind = sim::SizeDistributionDef::Kind;

namespace {

// The InputError of loading `text`, or a failed test when it loads.
InputError loadFailure(const std::string& name, const std::string& text) {
  const std::string path = test::scratchDir("guards-" + name) + "/" + name;
  test::writeFile(path, text);
  try {
    sim::loadSimulationConfig(path);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for " << name);
  return InputError({}, "");
}

// The InputError of building a simulation of `def`, or a failed test when it builds.
InputError buildFailure(const sim::SimulationDef& def) {
  try {
    sim::Simulation s(def);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError building the simulation");
  return InputError({}, "");
}

sim::SizeDistributionDef truncatedNormal(double mean, double std, double lo, double hi) {
  sim::SizeDistributionDef d;
  d.kind = Kind::normal;
  d.mean_radius = mean;
  d.std_radius = std;
  d.min_radius = lo;
  d.max_radius = hi;
  return d;
}

const std::string kNormalSize =
    "[fill.size]\n"
    "distribution = \"normal\"\n"
    "mean_radius_m = 0.01\n"
    "std_radius_m = 0\n"
    "min_radius_m = 0.002\n"
    "max_radius_m = 0.0025\n";

}  // namespace

TEST_CASE("a truncation window without probability is refused instead of sampled forever",
          "[sim][guards]") {
  SECTION("normal, std 0 and the mean outside the window") {
    const std::string problem = sim::validate(truncatedNormal(0.01, 0, 0.002, 0.0025));
    CHECK_THAT(problem, Catch::Contains("min_radius_m") && Catch::Contains("probability"));
  }
  SECTION("normal, the window far in a tail") {
    CHECK_FALSE(sim::validate(truncatedNormal(0.01, 0.001, 0.002, 0.0025)).empty());
    CHECK_FALSE(sim::validate(truncatedNormal(0.002, 1e-6, 0.00201, 0.0025)).empty());  // 10 sigma
    CHECK_FALSE(sim::validate(truncatedNormal(0.002, 1e300, 0.002, 0.0025)).empty());
  }
  SECTION("lognormal") {
    sim::SizeDistributionDef d;
    d.kind = Kind::lognormal;
    d.median_radius = 0.01;
    d.sigma = 0.01;
    d.min_radius = 0.002;
    d.max_radius = 0.0025;
    CHECK_THAT(sim::validate(d), Catch::Contains("lognormal"));
    d.sigma = 0;
    CHECK_FALSE(sim::validate(d).empty());
    d.median_radius = 0.0022;  // a point inside: fine
    CHECK(sim::validate(d).empty());
  }
  SECTION("std 0 with the mean inside, and a window in the body of the law, work as before") {
    for (double mean : {0.002, 0.0022, 0.0025}) {
      const sim::SizeDistributionDef d = truncatedNormal(mean, 0, 0.002, 0.0025);
      REQUIRE(sim::validate(d).empty());
      sim::Random random(7);
      for (double r : sim::sampleRadii(d, 50, random)) CHECK(r == mean);
    }
    CHECK(sim::validate(truncatedNormal(0.625e-3, 0.08e-3, 0.45e-3, 0.8e-3)).empty());
    CHECK(sim::validate(truncatedNormal(0.002, 0.0005, 0.0035, 0.004)).empty());  // 3-4 sigma
  }
  SECTION("from a config file: the size table's line") {
    const std::string text =
        test::replacedOnce(test::tinyConfigToml(), "[fill.size]\nradius_m = 0.0025\n", kNormalSize);
    const InputError e = loadFailure("normal.toml", text);
    CHECK(e.location().key == "fill[0].size.distribution");
    CHECK(e.location().line > 0);
    CHECK_THAT(std::string(e.what()),
               Catch::Contains("normal.toml:") && Catch::Contains("probability"));
  }
}

TEST_CASE("a poured material without an interaction is refused, not given zero coefficients",
          "[sim][guards]") {
  sim::SimulationDef d = test::tinyDef();
  d.materials.push_back({"glass", 1e7, 0.25, 2500});
  d.interactions.push_back({"glass", "glass", 0.3, 0.0, 0.9, 0.3});
  d.interactions.push_back({"glass", "coal", 0.3, 0.0, 0.9, 0.3});
  sim::PourDef pour;
  pour.material = "glass";
  pour.count = 2;
  pour.region_min = {-0.01, -0.01, 0.05};
  pour.region_max = {0.01, 0.01, 0.06};
  d.pours.push_back(pour);
  const InputError e = buildFailure(d);  // no glass-steel pair, and the walls are steel
  CHECK(e.location().key == "interaction");
  CHECK_THAT(e.detail(), Catch::Contains("'glass'") && Catch::Contains("'steel'"));
  d.interactions.push_back({"glass", "steel", 0.3, 0.0, 0.9, 0.3});
  CHECK_NOTHROW(sim::Simulation(d));
}

TEST_CASE("a snapshot interval below the time step is refused", "[sim][guards]") {
  sim::SimulationDef d = test::tinyDef();
  d.snapshot_interval = 1e-15;
  const InputError e = buildFailure(d);
  CHECK(e.location().key == "simulation.snapshot_interval_s");
  CHECK_THAT(e.detail(), Catch::Contains("dt_s"));
  d.snapshot_interval = d.dt;  // one a step: fine
  CHECK_NOTHROW(sim::Simulation(d));
  d.snapshot_interval = 0;
  CHECK_NOTHROW(sim::Simulation(d));
}

TEST_CASE("particles, fills and pours outside the domain are refused with the key",
          "[sim][guards]") {
  SECTION("a sphere") {
    const std::string text = test::tinyConfigToml() +
                             "\n[[sphere]]\nmaterial = \"coal\"\nposition_m = [0.5, 0.0, 0.05]\n"
                             "radius_m = 0.0025\n";
    const InputError e = loadFailure("sphere.toml", text);
    CHECK(e.location().key == "sphere[0].position_m");
    CHECK(e.location().line == test::lineContaining(text, "position_m = [0.5"));
    CHECK_THAT(e.detail(), Catch::Contains("outside the domain"));
  }
  SECTION("a frozen sphere outside is left alone (it never moves)") {
    sim::SimulationDef d = test::tinyDef();
    d.spheres.push_back({"coal", {0.5, 0, 0.05}, 0.0025, {}, {}, true});
    CHECK_NOTHROW(sim::Simulation(d));
  }
  SECTION("a pour region") {
    const std::string text = test::tinyConfigToml() +
                             "\n[[pour]]\nmaterial = \"coal\"\ncount = 5\n"
                             "region_min_m = [-0.01, -0.01, 0.05]\n"
                             "region_max_m = [0.01, 0.01, 0.2]\n[pour.size]\nradius_m = 0.0025\n";
    const InputError e = loadFailure("pour.toml", text);
    CHECK(e.location().key == "pour[0].region_max_m");
    CHECK(e.location().line == test::lineContaining(text, "region_max_m = [0.01, 0.01, 0.2]"));
  }
  SECTION("a fill region: where its lattice puts particles") {
    sim::SimulationDef d = test::tinyDef();
    sim::LatticeFillDef fill;
    fill.material = "coal";
    fill.count = 30;
    fill.region_min = {0.03, -0.01, 0.001};  // x up to 0.07, the domain ends at 0.05
    fill.region_max = {0.07, 0.01, 0.02};
    d.fills.push_back(fill);
    const InputError e = buildFailure(d);
    CHECK(e.location().key == "fill[0].region_max_m");
    CHECK_THAT(e.detail(), Catch::Contains("outside the domain"));
    d.fills[0].count = 4;  // 4 sites along x, centres up to 0.0484 (+ jitter): inside
    CHECK_NOTHROW(sim::Simulation(d));
  }
}

// (A count of 1e9 is run by test_cli_guards.cpp under a memory limit: refused before any
// allocation there too. Here a count that would not allocate much if the check came late.)
TEST_CASE("a fill count the lattice cannot hold is refused", "[sim][guards]") {
  sim::SimulationDef d = test::tinyDef();
  sim::LatticeFillDef fill;
  fill.material = "coal";
  fill.count = 100000;
  fill.region_min = {-0.01, -0.01, 0.001};
  fill.region_max = {0.01, 0.01, 0.02};
  d.fills.push_back(fill);
  const InputError e = buildFailure(d);
  CHECK(e.location().key == "fill[0].count");
  CHECK_THAT(e.detail(), Catch::Contains("holds 27 lattice sites") && Catch::Contains("100000"));
  // A region so large that its sites overflow a 64-bit count: only its first sites are used.
  d.fills[0].region_max = {1e300, 1e300, 1e300};
  d.fills[0].count = 3;
  const sim::Simulation s(d);
  CHECK(s.particles().size() == 5);  // and the two spheres
}

TEST_CASE("a duplicate interaction is refused", "[sim][guards]") {
  const std::string text =
      test::tinyConfigToml() +
      "\n[[interaction]]\nmaterials = [\"steel\", \"coal\"]\nstatic_friction = 0.1\n"
      "restitution = 0.9\n";
  const InputError e = loadFailure("dup.toml", text);
  CHECK(e.location().key == "interaction[2].materials");
  CHECK(e.location().line == test::lineContaining(text, "materials = [\"steel\", \"coal\"]"));
  CHECK_THAT(e.detail(), Catch::Contains("duplicate") && Catch::Contains("interaction[1]"));
}

TEST_CASE("a clump shape the volume grid cannot resolve is refused", "[sim][guards]") {
  sim::ClumpShapeDef far{"dumbbell", {{{0, 0, 0}, 0.001}, {{5, 0, 0}, 0.001}}, 1};
  CHECK_THAT(sim::shapeProblem(far), Catch::Contains("sphere[0]") && Catch::Contains("units"));
  sim::ClumpShapeDef pair{"pair", {{{-0.3, 0, 0}, 0.5}, {{0.3, 0, 0}, 0.5}}, 1};
  CHECK(sim::shapeProblem(pair).empty());
  // A small sphere inside a big one changes nothing and is fine, however small.
  sim::ClumpShapeDef inner{"inner", {{{0, 0, 0}, 1.0}, {{0.5, 0, 0}, 1e-6}}, 1};
  CHECK(sim::shapeProblem(inner).empty());

  const std::string text = test::tinyConfigToml() +
                           "\n[[shape]]\nname = \"dumbbell\"\n[[shape.sphere]]\n"
                           "center_m = [0.0, 0.0, 0.0]\nradius_m = 0.001\n[[shape.sphere]]\n"
                           "center_m = [5.0, 0.0, 0.0]\nradius_m = 0.001\n";
  const InputError e = loadFailure("shape.toml", text);
  CHECK(e.location().line > 0);
  CHECK_THAT(std::string(e.what()), Catch::Contains("shape.toml:") &&
                                        Catch::Contains("'dumbbell'") &&
                                        Catch::Contains("too small"));

  sim::SimulationDef d = test::tinyDef();
  d.shapes.push_back(far);
  CHECK(buildFailure(d).location().key == "shape[0].sphere");
}

TEST_CASE("a --set key with a bad index is refused as unknown, naming it", "[sim][guards]") {
  const std::string path = test::scratchDir("guards-set") + "/tiny.toml";
  test::writeFile(path, test::tinyConfigToml());
  for (const std::string key :
       {"simulation.a[x]", "simulation.a[]", "simulation.a[99999999999999999999]"}) {
    INFO(key);
    try {
      sim::loadSimulationConfig(path, {key + "=1"});
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK_THAT(std::string(e.what()), Catch::Contains(key));
    }
  }
}
