// Inclined plane (incline_test.h): a block that cannot roll slips when tan(tilt) = mu_s (Coulomb;
// the analytic slip angle atan(mu_s)): a pair lying flat with its axis down the slope on the
// boundary material, a rotation-locked sphere on a plane of its own material, within 1 deg; a
// free sphere rolls long before (tan ~ mu_r).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "graintwin/sim/rigs/incline_test.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "sim_test_util.h"

using namespace graintwin;
using namespace graintwin::sim;
using namespace graintwin::sim::rigs;

namespace {

const std::string kRoot = GRAINTWIN_SOURCE_DIR;
const std::string kIncline = kRoot + "/datasets/rigs/incline.toml";
const std::string kDry = kRoot + "/datasets/materials/washed-coal-dry.toml";
constexpr double kDeg = std::numbers::pi / 180;

// Starts 6 deg below the analytic slip angle and tilts at 4 deg/s (overshoot ~0.2 deg).
InclineMeasurement slipOf(const std::vector<std::string>& overrides, double mu) {
  RigInputs<InclineRigDef> in = loadRigInputs(kIncline, kDry, overrides, readInclineRig);
  in.rig.start_angle = std::atan(mu) - 6 * kDeg;
  in.rig.tilt_rate = 4 * kDeg;
  return runIncline(in.rig, in.material);
}

}  // namespace

TEST_CASE("inclined plane: a flat pair slips at atan(mu_s) of the boundary", "[rigs][incline]") {
  for (double mu : {0.43, 0.7}) {
    const InclineMeasurement r = slipOf(
        {"particle.shape=pair", "particle_boundary.static_friction=" + std::to_string(mu)}, mu);
    INFO("mu_s " << mu << ": slip at " << r.slip_angle / kDeg << " deg, atan "
                 << std::atan(mu) / kDeg);
    GT_REPORT("incline pair on boundary, mu_s " << mu << ": slip at " << r.slip_angle / kDeg
                                                << " deg, atan(mu_s) " << std::atan(mu) / kDeg);
    REQUIRE(r.slipped);
    CHECK(r.input_friction == Approx(mu));
    CHECK(std::abs(r.slip_angle - std::atan(mu)) < 1 * kDeg);
    CHECK(r.slip_angle > std::atan(mu) - 0.3 * kDeg);  // never before Coulomb allows it
  }
}

TEST_CASE("inclined plane: a rotation-locked sphere on its own material slips at atan(mu_s)",
          "[rigs][incline]") {
  const InclineMeasurement r =
      slipOf({"particle.shape=sphere", "plane.material=particle", "mu_s=0.6"}, 0.6);
  GT_REPORT("incline locked sphere on particle plate, mu_s 0.6: slip at " << r.slip_angle / kDeg
                                                                          << " deg, atan 30.96");
  REQUIRE(r.slipped);
  CHECK(std::abs(r.slip_angle - std::atan(0.6)) < 1 * kDeg);
  // Free to rotate it rolls at tan(theta) ~ mu_r = 0.1, far below atan(0.6) = 31 deg.
  RigInputs<InclineRigDef> in = loadRigInputs(
      kIncline, kDry,
      {"particle.shape=sphere", "particle.lock_rotation=false", "plane.material=particle"},
      readInclineRig);
  in.rig.start_angle = 2 * kDeg;
  in.rig.tilt_rate = 4 * kDeg;
  const InclineMeasurement free = runIncline(in.rig, in.material);
  GT_REPORT("incline free sphere, mu_r 0.1: rolls at " << free.slip_angle / kDeg << " deg");
  REQUIRE(free.slipped);
  CHECK(free.slip_angle < 12 * kDeg);
}
