// Tolerances from TOML: defaults, values in the keys' units, located errors.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "graintwin/compare/tolerances.h"
#include "graintwin/core/error.h"
#include "graintwin/core/units.h"

using namespace graintwin;
using namespace graintwin::compare;

namespace {

// Files in the test's output directory; the errors name them as given.
std::string writeToml(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(GRAINTWIN_COMPARE_TEST_DIR);
  const std::string path = std::string(GRAINTWIN_COMPARE_TEST_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

InputError errorOf(const std::string& path) {
  try {
    readTolerancesFile(path);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no error for " << path);
  throw;
}

}  // namespace

TEST_CASE("tolerance defaults are the issue's", "[compare][tolerances]") {
  const Tolerances t;
  CHECK(t.discharge_time_rel == 0.15);
  CHECK(t.angle == Approx(2 * units::deg));
  CHECK(t.bulk_density_rel == 0.05);
  CHECK_THAT(describeTolerances(), Catch::Contains("angle_deg"));
}

TEST_CASE("tolerances read from TOML in the keys' units", "[compare][tolerances]") {
  const Tolerances t = readTolerancesFile(writeToml("tol_ok.toml", R"(
[tolerances]
angle_deg = 1.5
profile_rmse_mm = 3
discharge_time_rel = 0.1
arrival_time_s = 0.02
drum_angle_deg = 0.5
)"));
  CHECK(t.angle == Approx(1.5 * units::deg));
  CHECK(t.profile_rmse == Approx(3e-3));
  CHECK(t.discharge_time_rel == 0.1);
  CHECK(t.arrival_time == 0.02);
  CHECK(t.bulk_density_rel == 0.05);  // default kept
  const auto values = toleranceValues(t);
  CHECK(t.drum_angle == Approx(0.5 * units::deg));
  CHECK(t.drum_surface_rmse == 1e-3);  // default kept
  REQUIRE(values.size() == 13);        // 10 for piles and hoppers, 3 for drums
  CHECK(values[11].first == "drum_angle_deg");
  CHECK(values[11].second == Approx(0.5));
  CHECK(values[0].first == "profile_rmse_mm");
  CHECK(values[0].second == Approx(3));
}

TEST_CASE("tolerance config errors are located", "[compare][tolerances]") {
  const InputError unknown =
      errorOf(writeToml("tol_unknown.toml", "[tolerances]\nangle_deg = 1\nangel_deg = 2\n"));
  CHECK(unknown.location().file == std::string(GRAINTWIN_COMPARE_TEST_DIR) + "/tol_unknown.toml");
  CHECK(unknown.location().key == "tolerances.angel_deg");
  CHECK(unknown.location().line == 3);
  CHECK_THAT(unknown.detail(), Catch::Contains("unknown key"));

  const InputError range =
      errorOf(writeToml("tol_range.toml", "[tolerances]\n\nforce_nrmse = -0.1\n"));
  CHECK(range.location().key == "tolerances.force_nrmse");
  CHECK(range.location().line == 3);
  CHECK_THAT(range.detail(), Catch::Contains("(0, inf"));

  const InputError type =
      errorOf(writeToml("tol_type.toml", "[tolerances]\nangle_deg = \"two\"\n"));
  CHECK(type.location().key == "tolerances.angle_deg");

  const InputError stray =
      errorOf(writeToml("tol_stray.toml", "[tolerances]\n[tolerance]\nangle_deg = 1\n"));
  CHECK_THAT(stray.location().key, Catch::Contains("tolerance"));

  const InputError missing = errorOf(writeToml("tol_missing.toml", "angle_deg = 1\n"));
  CHECK(missing.location().key == "tolerances");
}
