// Pile measurement on particle arrangements of known geometry: spheres packed into a cone of
// known angle and height, measured by the side view, h(r) and the flank fit.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "graintwin/sim/rigs/pile_measure.h"

using namespace graintwin;
using namespace graintwin::sim::rigs;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Spheres of radius r on a jittered cubic lattice of pitch 2r whose centres lie inside the cone
// z <= height - rho tan(angle) about (ax, ay), above the base z = 0.
SphereSet cone(double angle, double height, double r, double ax, double ay) {
  SphereSet s;
  const double reach = height / std::tan(angle);
  const int n = static_cast<int>(reach / (2 * r)) + 1;
  unsigned state = 12345;
  auto jitter = [&] {
    state = state * 1664525u + 1013904223u;
    return ((state >> 8) / 16777216.0 - 0.5) * 0.2 * r;
  };
  for (int k = 0; 2 * r * k + r < height; ++k)
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i) {
        const Vec3 c{ax + 2 * r * i + jitter(), ay + 2 * r * j + jitter(), r + 2 * r * k};
        if (c.z > height - std::hypot(c.x - ax, c.y - ay) * std::tan(angle)) continue;
        s.centre.push_back(c);
        s.radius.push_back(r);
      }
  return s;
}

}  // namespace

TEST_CASE("side view of a packed cone: angle within 1 deg, height within one diameter",
          "[rigs][profile]") {
  const double r = 1.5e-3, height = 0.06;
  for (double angle_deg : {25.0, 35.0, 45.0}) {
    const SphereSet s = cone(angle_deg * kDeg, height, r, 0.013, -0.007);
    const PileMeasurement m = measurePileOf(s, 0.0, 1e-3, FlankWindow{}, 16);
    INFO("cone angle " << angle_deg << " deg, " << s.centre.size() << " spheres");
    CHECK(std::abs(m.side.left.angle / kDeg - angle_deg) < 1.0);
    CHECK(std::abs(m.side.right.angle / kDeg - angle_deg) < 1.0);
    CHECK(std::abs(m.side.angle_of_repose / kDeg - angle_deg) < 1.0);
    CHECK(m.side.angle_fit_stderr / kDeg < 0.5);
    CHECK(std::abs(m.side.pile_height - height) < 2 * r);
    // The axis from the silhouettes' centre of mass, not assumed.
    CHECK(std::abs(m.side.axis_x - 0.013) < 1e-3);
    CHECK(std::abs(m.axis_y + 0.007) < 1e-3);
    // Base diameter: the lowest layer (centres at z = r) reaches (height - r) / tan from the
    // axis, its silhouettes r further; within the lattice pitch on each side.
    const double toe = (height - r) / std::tan(angle_deg * kDeg) + r;
    CHECK(std::abs(m.side.base_diameter - 2 * toe) < 6 * r);
  }
}

TEST_CASE("side-view profile is on the requested grid, centred on the axis", "[rigs][profile]") {
  const SphereSet s = cone(35 * kDeg, 0.04, 1.5e-3, 0.0, 0.0);
  const PileMeasurement m = measurePileOf(s, 0.0, 1e-3, FlankWindow{}, 16);
  REQUIRE(m.profile.size() > 10);
  for (size_t i = 1; i < m.profile.size(); ++i)
    CHECK(m.profile.x[i] - m.profile.x[i - 1] == Approx(1e-3).margin(1e-12));
  // Symmetric pile: the centred profile's silhouette axis is at 0.
  CHECK(std::abs(silhouetteAxis(m.profile)) < 1e-4);
}

TEST_CASE("azimuthal h(r) of a cone falls at the cone's slope", "[rigs][profile]") {
  const double angle = 30 * kDeg, height = 0.05;
  const SphereSet s = cone(angle, height, 1.5e-3, 0.005, 0.004);
  const PileMeasurement m = measurePileOf(s, 0.0, 1e-3, FlankWindow{}, 16);
  // Least-squares slope of h(r) over the middle of the flank.
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double reach = height / std::tan(angle);
  for (size_t i = 0; i < m.radial.size(); ++i) {
    const double r = m.radial.x[i];
    if (r < 0.2 * reach || r > 0.8 * reach) continue;
    n += 1, sx += r, sy += m.radial.h[i], sxx += r * r, sxy += r * m.radial.h[i];
  }
  REQUIRE(n > 10);
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  CHECK(std::abs(std::atan(-slope) / kDeg - 30.0) < 1.5);
  CHECK(std::abs(m.radial.h.front() - height) < 3e-3);
}

TEST_CASE("an empty arrangement gives an empty profile and a warning", "[rigs][profile]") {
  const PileMeasurement m = measurePileOf(SphereSet{}, 0.0, 1e-3, FlankWindow{}, 16);
  CHECK(m.profile.empty());
  CHECK(m.side.pile_height == 0);
  CHECK_FALSE(m.side.warnings.empty());
}
