// Config errors from a simulation TOML file: InputError with the file, the line and the key.
#include <catch2/catch.hpp>

#include "graintwin/sim/config_file.h"
#include "output_test_util.h"

using namespace graintwin;

namespace {

struct Failure {
  InputLocation location;
  std::string message;
};

Failure loadFailure(const std::string& name, const std::string& text) {
  const std::string path = test::scratchDir("config-" + name) + "/" + name;
  test::writeFile(path, text);
  try {
    sim::loadSimulationConfig(path);
  } catch (const InputError& e) {
    return {e.location(), e.what()};
  }
  FAIL("no InputError for " << name);
  return {};
}

}  // namespace

TEST_CASE("a valid config loads, with overrides and its text kept verbatim", "[sim][config]") {
  const std::string path = test::scratchDir("config-ok") + "/ok.toml";
  test::writeFile(path, test::tinyConfigToml());
  const auto config = sim::loadSimulationConfig(path, {"simulation.end_time_s=0.5"});
  CHECK(config.def.end_time == 0.5);
  CHECK(config.def.fills.at(0).count == 27);
  CHECK(config.text == test::tinyConfigToml());
}

TEST_CASE("an unknown key is refused with file and line", "[sim][config]") {
  const std::string text =
      test::replacedOnce(test::tinyConfigToml(), "dt_s = 1e-5\n", "dt_s = 1e-5\ndt = 1\n");
  const Failure f = loadFailure("unknown.toml", text);
  CHECK(f.location.file.find("unknown.toml") != std::string::npos);
  CHECK(f.location.line == test::lineContaining(text, "dt = 1"));
  CHECK(f.location.key == "simulation.dt");
  CHECK_THAT(f.message, Catch::Contains("unknown.toml:" + std::to_string(f.location.line)) &&
                            Catch::Contains("unknown key"));
}

TEST_CASE("an out-of-range coefficient of restitution is refused with the valid range",
          "[sim][config]") {
  const std::string text =
      test::replacedOnce(test::tinyConfigToml(), "restitution = 0.55", "restitution = 1.5");
  const Failure f = loadFailure("cor.toml", text);
  CHECK(f.location.line == test::lineContaining(text, "restitution = 1.5"));
  CHECK(f.location.key == "interaction[0].restitution");
  CHECK_THAT(f.message, Catch::Contains("cor.toml:") && Catch::Contains("(0, 1]"));
}

TEST_CASE("a missing material is refused where it is referenced or where its key is missing",
          "[sim][config]") {
  SECTION("a fill names a material that is not defined") {
    const std::string text = test::replacedOnce(
        test::tinyConfigToml(), "material = \"coal\"\ncount", "material = \"coal2\"\ncount");
    const Failure f = loadFailure("undefined.toml", text);
    CHECK(f.location.file.find("undefined.toml") != std::string::npos);
    CHECK(f.location.line == test::lineContaining(text, "material = \"coal2\""));
    CHECK_THAT(f.message,
               Catch::Contains("unknown material 'coal2'") && Catch::Contains("'coal', 'steel'"));
  }
  SECTION("a material table lacks its density") {
    const std::string text =
        test::replacedOnce(test::tinyConfigToml(), "density_kg_m3 = 1430\n", "");
    const Failure f = loadFailure("nodensity.toml", text);
    CHECK(f.location.line > 0);
    CHECK(f.location.line <= test::lineContaining(text, "name = \"coal\""));
    CHECK_THAT(f.message, Catch::Contains("nodensity.toml:") && Catch::Contains("density_kg_m3"));
  }
}

TEST_CASE("a syntax error names the file and line", "[sim][config]") {
  const std::string text =
      test::replacedOnce(test::tinyConfigToml(), "threads = 1", "threads = = 1");
  const Failure f = loadFailure("syntax.toml", text);
  CHECK(f.location.line == test::lineContaining(text, "threads = = 1"));
  CHECK_THAT(f.message, Catch::Contains("syntax.toml:"));
}

TEST_CASE("errors raised later by the engine are located in the config", "[sim][config]") {
  const std::string path = test::scratchDir("config-late") + "/late.toml";
  const std::string text = test::tinyConfigToml();
  test::writeFile(path, text);
  const auto config = sim::loadSimulationConfig(path);
  const InputError late(InputLocation{"", 0, 0, "fill[0].count"}, "too many");
  const InputError located = sim::locateInConfig(late, config.root);
  CHECK(located.location().file == path);
  CHECK(located.location().line == test::lineContaining(text, "count = 27"));
  CHECK(located.detail() == "too many");
}

TEST_CASE("scene keys load: wall removal, deletion, sinks and pack insertion", "[sim][config]") {
  std::string text = test::replacedOnce(test::tinyConfigToml(), "threads = 1\n",
                                        "threads = 1\nleaving_domain = \"delete\"\n");
  text +=
      "remove_at_s = 0.002\n"
      "\n[[sink]]\nname = \"tray\"\nregion_min_m = [-0.05, -0.05, -0.01]\n"
      "region_max_m = [0.05, 0.05, -0.005]\n"
      "\n[[pour]]\nmaterial = \"coal\"\nmethod = \"pack\"\nsolid_fraction = 0.2\n"
      "region = \"box\"\nregion_min_m = [-0.02, -0.02, 0.03]\nregion_max_m = [0.02, 0.02, 0.06]\n"
      "[pour.size]\nradius_m = 0.002\n";
  const std::string path = test::scratchDir("config-scene") + "/scene.toml";
  test::writeFile(path, text);
  const auto config = sim::loadSimulationConfig(path);
  CHECK(config.def.leaving_domain == sim::LeavingDomain::remove);
  CHECK(config.def.walls.at(0).remove_at == 0.002);
  REQUIRE(config.def.sinks.size() == 1);
  CHECK(config.def.sinks[0].name == "tray");
  CHECK(config.def.sinks[0].region_max.z == -0.005);
  CHECK(config.def.pours.at(0).method == sim::PourMethod::pack);
  CHECK(config.def.pours[0].solid_fraction == 0.2);

  // count and solid_fraction together, and an attempt count with pack: refused where written.
  const std::string both =
      test::replacedOnce(text, "solid_fraction = 0.2\n", "solid_fraction = 0.2\ncount = 10\n");
  Failure f = loadFailure("both.toml", both);
  CHECK(f.location.line == test::lineContaining(both, "count = 10"));
  CHECK_THAT(f.message, Catch::Contains("count or solid_fraction"));
  const std::string tries =
      test::replacedOnce(text, "solid_fraction = 0.2\n", "solid_fraction = 0.2\nattempts = 10\n");
  f = loadFailure("tries.toml", tries);
  CHECK(f.location.line == test::lineContaining(tries, "attempts = 10"));
  const std::string early = test::replacedOnce(text, "remove_at_s = 0.002", "remove_at_s = 1e-6");
  f = loadFailure("early.toml", early);
  CHECK(f.location.key == "wall[0].remove_at_s");
  CHECK_THAT(f.message, Catch::Contains("half a time step"));
}

TEST_CASE("limit_normal_force is read per interaction, off by default; a non-boolean is refused",
          "[sim][config][limit]") {
  const std::string path = test::scratchDir("config-limit") + "/limit.toml";
  test::writeFile(path, test::tinyConfigToml());
  CHECK_FALSE(sim::loadSimulationConfig(path).def.interactions.at(0).limit_normal_force);
  const std::string on = test::replacedOnce(test::tinyConfigToml(), "restitution = 0.55",
                                            "restitution = 0.55\nlimit_normal_force = true");
  test::writeFile(path, on);
  CHECK(sim::loadSimulationConfig(path).def.interactions.at(0).limit_normal_force);
  const std::string bad = test::replacedOnce(test::tinyConfigToml(), "restitution = 0.55",
                                             "restitution = 0.55\nlimit_normal_force = 1");
  const Failure f = loadFailure("limit-bad.toml", bad);
  CHECK(f.location.line == test::lineContaining(bad, "limit_normal_force = 1"));
  CHECK(f.location.key == "interaction[0].limit_normal_force");
}
