// Rig and material descriptions: the bundled files load; a missing or impossible field fails
// with the file, the line and the key; --set overrides reach the file that holds the key.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>

#include "graintwin/sim/rigs/rig_file.h"
#include "rig_file_edit.h"

using namespace graintwin;
using namespace graintwin::sim::rigs;
using namespace graintwin::test;

namespace {

const std::string kRoot = GRAINTWIN_SOURCE_DIR;
const std::string kRig60 = kRoot + "/datasets/rigs/slump-60mm.toml";
const std::string kRig100 = kRoot + "/datasets/rigs/slump-100mm.toml";
const std::string kDry = kRoot + "/datasets/materials/washed-coal-dry.toml";

struct Failure {
  InputLocation where;
  std::string message;
};

Failure failureOf(const std::string& rig, const std::string& material) {
  try {
    loadSlumpInputs(rig, material);
  } catch (const InputError& e) {
    return {e.location(), e.what()};
  }
  FAIL("expected an InputError");
  return {};
}

}  // namespace

TEST_CASE("the bundled rigs and materials load", "[rigs][config]") {
  for (const auto& rig : {kRig60, kRig100})
    for (const char* m : {"washed-coal-dry", "washed-coal-7.5wb", "washed-coal-15wb"}) {
      const SlumpInputs in = loadSlumpInputs(rig, kRoot + "/datasets/materials/" + m + ".toml");
      CHECK(in.rig.base_diameter == Approx(0.15));
      CHECK(in.material.particle.density == Approx(1430));
      CHECK(in.material.size_scale == Approx(4));
      CHECK(in.material.shapes.empty());
    }
  const SlumpInputs a = loadSlumpInputs(kRig60, kDry);
  CHECK(a.rig.tube_inner_diameter == Approx(0.06));
  CHECK(a.rig.fill_height == Approx(0.15));
  CHECK(a.material.loose_bulk_density == Approx(788));
  CHECK(a.material.particle_particle.rolling_friction == Approx(0.1));
  const SlumpInputs b =
      loadSlumpInputs(kRig100, kRoot + "/datasets/materials/washed-coal-7.5wb.toml");
  CHECK(b.rig.tube_inner_diameter == Approx(0.1));
  CHECK(b.rig.fill_height == Approx(0.1));
  CHECK(b.material.particle_particle.cohesion_energy_density == Approx(3e6));
  CHECK(b.material.reference_youngs_modulus == Approx(2.43e9));
}

TEST_CASE("set (--set) overrides go to the file holding the key", "[rigs][config]") {
  const SlumpInputs in = loadSlumpInputs(
      kRig60, kDry,
      {"mu_r=0.05", "fill_height_mm=120", "particles.kind=clumps", "cor=0.78", "seed=7"});
  CHECK(in.material.particle_particle.rolling_friction == Approx(0.05));
  CHECK(in.material.particle_particle.restitution == Approx(0.78));
  CHECK(in.rig.fill_height == Approx(0.12));
  CHECK(in.rig.seed == 7);
  REQUIRE(in.material.shapes.size() == 2);
  CHECK(in.material.shapes[1].shape.members.size() == 3);
  try {
    loadSlumpInputs(kRig60, kDry, {"no_such_key=1"});
    FAIL("expected an error");
  } catch (const InputError& e) {
    CHECK(e.location().key == "--set no_such_key");
  }
  // restitution is in both particle_particle and particle_boundary: ambiguous as a bare key.
  CHECK_THROWS_AS(loadSlumpInputs(kRig60, kDry, {"restitution=0.5"}), InputError);
}

TEST_CASE("a rig with a missing or impossible field fails with file, line and key",
          "[rigs][config]") {
  checkFieldErrors(
      kRig60, "rig.toml", [](const std::string& path) { loadSlumpInputs(path, kDry); },
      {
          {"^inner_diameter_mm", "", "tube.inner_diameter_mm", "", "[tube]"},
          {"^inner_diameter_mm", "inner_diameter_mm = -60", "tube.inner_diameter_mm",
           "inner_diameter_mm", ""},
          {"^height_mm", "", "fill.height_mm", "", "[fill]"},
          {"^height_mm", "height_mm = 250", "fill.height_mm", "height_mm", ""},
          {"^facets", "facets = 30", "tube.facets", "facets", ""},
          {"^diameter_mm", "diameter_mm = 50", "base.diameter_mm", "diameter_mm", ""},
          {"^diameter_mm", "", "base.diameter_mm", "", "[base]"},
          {"^pivot_height_mm", "pivot_height_mm = 100", "release.pivot_height_mm",
           "pivot_height_mm", ""},
          {"^swing_angle_deg", "swing_angle_deg = 120", "release.swing_angle_deg",
           "swing_angle_deg", ""},
          {"^swing_speed_deg_s", "swing_speed_deg_s = 0", "release.swing_speed_deg_s",
           "swing_speed_deg_s", ""},
          {"^type = \"swing_arm\"", "type = \"swing\"", "release.type", "type = \"swing\"", ""},
          {"^time_limit_s = 3.0", "time_limit_s = 0.1", "run.min_time_s", "min_time_s", ""},
          {"^rest_speed_mm_s", "rest_speed_mm_s = -5", "run.rest_speed_mm_s", "rest_speed_mm_s",
           ""},
          {"^flank_high_fraction", "flank_high_fraction = 0.1", "measure.flank_high_fraction",
           "flank_high_fraction", ""},
          {"^catch_depth_mm", "catch_depth_mm = 50\ncatch_dept_mm = 5", "base.catch_dept_mm",
           "catch_dept_mm", ""},
      });
}

TEST_CASE("a material with a missing or impossible field fails with file, line and key",
          "[rigs][config]") {
  struct Case {
    const char* line_pattern;
    const char* replacement;
    const char* key;
    const char* line_prefix;
  };
  const Case cases[] = {
      {"^density_kg_m3 = 1430", "", "material.density_kg_m3", "[material]"},
      {"^restitution = 0.55", "restitution = 1.5", "particle_particle.restitution", "restitution"},
      {"^static_friction = 0.43", "static_friction = -1", "particle_boundary.static_friction",
       "static_friction = -1"},
      {"^loose_bulk_density_kg_m3", "loose_bulk_density_kg_m3 = 1500",
       "material.loose_bulk_density_kg_m3", "loose_bulk_density_kg_m3"},
      {"^size_scale", "size_scale = 0", "particles.size_scale", "size_scale"},
      {"^rolling_model", "rolling_model = \"zhou\"", "contact_models.rolling_model",
       "rolling_model"},
      {"^mean_radius_m", "", "particles.size.mean_radius_m", "[particles.size]"},
  };
  for (const Case& c : cases) {
    const std::string text = edited(kDry, c.line_pattern, c.replacement);
    const std::string path = writeTemp("material.toml", text);
    const Failure f = failureOf(kRig60, path);
    INFO(c.key << ": " << f.message);
    CHECK(f.where.file == path);
    CHECK(f.where.key == c.key);
    CHECK(f.where.line == lineOf(text, c.line_prefix));
  }
}
