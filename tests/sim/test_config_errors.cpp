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
