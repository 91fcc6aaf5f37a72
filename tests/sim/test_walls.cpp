// Wall geometry (wallDistance for every wall type, inside and outside, at the rims), rotations
// and wall motion (advanceWall), against hand-computed geometry.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "graintwin/sim/wall.h"

using namespace graintwin;
using namespace graintwin::sim;

namespace {

WallDef wall(WallType type, Vec3 point, Vec3 normal, double radius = 0, double inner = 0,
             double length = 0, bool inside = true) {
  WallDef w;
  w.name = "w";
  w.material = "m";
  w.type = type;
  w.point = point;
  w.normal = normal;
  w.radius = radius;
  w.inner_radius = inner;
  w.length = length;
  w.inside = inside;
  return w;
}

void checkVec(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  INFO("(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y << ", " << b.z << ")");
  CHECK(norm(a - b) <= tol);
}

}  // namespace

TEST_CASE("plane: one-sided signed distance along the normal", "[sim][wall]") {
  const WallDef w = wall(WallType::plane, {0, 0, 1}, {0, 0, 1});
  Vec3 n;
  double d = 0;
  REQUIRE(wallDistance(w, {0.3, -2, 1.004}, 0.005, n, d));
  CHECK(d == Approx(0.004));
  checkVec(n, {0, 0, 1});
  CHECK_FALSE(wallDistance(w, {0.3, -2, 1.006}, 0.005, n, d));
  // Behind the plane (a sphere that has sunk in) the distance is negative.
  REQUIRE(wallDistance(w, {0, 0, 0.998}, 0.005, n, d));
  CHECK(d == Approx(-0.002));
  CHECK_FALSE(wallDistance(w, {0, 0, 0.99}, 0.005, n, d));
  // A tilted plane: x + y = 0.1, normal (1,1,0)/sqrt 2.
  const WallDef t = wall(WallType::plane, {0.1, 0, 0}, Vec3{1, 1, 0} * (1 / std::sqrt(2.0)));
  REQUIRE(wallDistance(t, {0.102, 0.002, 5}, 0.005, n, d));
  CHECK(d == Approx(0.004 / std::sqrt(2.0)));
}

TEST_CASE("disk: two-sided face, rim beyond the radius", "[sim][wall]") {
  const WallDef w = wall(WallType::disk, {0, 0, 0}, {0, 0, 1}, 0.05);
  Vec3 n;
  double d = 0;
  REQUIRE(wallDistance(w, {0.02, 0, 0.003}, 0.005, n, d));
  CHECK(d == Approx(0.003));
  checkVec(n, {0, 0, 1});
  REQUIRE(wallDistance(w, {0.02, 0.01, -0.003}, 0.005, n, d));
  CHECK(d == Approx(0.003));
  checkVec(n, {0, 0, -1});
  // Beyond the rim: nearest point (0.05, 0, 0), offset (0.003, 0, 0.004), distance 0.005.
  REQUIRE(wallDistance(w, {0.053, 0, 0.004}, 0.006, n, d));
  CHECK(d == Approx(0.005));
  checkVec(n, {0.6, 0, 0.8});
  CHECK_FALSE(wallDistance(w, {0.053, 0, 0.004}, 0.0049, n, d));
  CHECK_FALSE(wallDistance(w, {0.06, 0, 0}, 0.005, n, d));
  // In the rim's plane just outside: purely radial.
  REQUIRE(wallDistance(w, {0, -0.052, 0}, 0.005, n, d));
  CHECK(d == Approx(0.002));
  checkVec(n, {0, -1, 0});
}

TEST_CASE("annulus: face between the radii, inner and outer rims", "[sim][wall]") {
  const WallDef w = wall(WallType::annulus, {0, 0, 0.1}, {0, 0, 1}, 0.05, 0.02);
  Vec3 n;
  double d = 0;
  REQUIRE(wallDistance(w, {0.03, 0, 0.102}, 0.005, n, d));
  CHECK(d == Approx(0.002));
  checkVec(n, {0, 0, 1});
  // In the hole near the inner rim (0.02, 0, 0.1): offset (-0.002, 0, 0.0015), distance 0.0025.
  REQUIRE(wallDistance(w, {0.018, 0, 0.1015}, 0.005, n, d));
  CHECK(d == Approx(0.0025));
  checkVec(n, {-0.8, 0, 0.6});
  // On the axis, far from the inner rim: no contact.
  CHECK_FALSE(wallDistance(w, {0, 0, 0.101}, 0.005, n, d));
  // Outer rim from below.
  REQUIRE(wallDistance(w, {0, 0.053, 0.096}, 0.006, n, d));
  CHECK(d == Approx(0.005));
  checkVec(n, {0, 0.6, -0.8});
}

TEST_CASE("cylinder: lateral surface inside and outside, rim circles beyond the ends", "[sim][wall]") {
  const WallDef in = wall(WallType::cylinder, {0, 0, 0}, {0, 0, 1}, 0.04, 0, 0.1, true);
  const WallDef out = wall(WallType::cylinder, {0, 0, 0}, {0, 0, 1}, 0.04, 0, 0.1, false);
  Vec3 n;
  double d = 0;
  SECTION("inside") {
    REQUIRE(wallDistance(in, {0.037, 0, 0.05}, 0.005, n, d));
    CHECK(d == Approx(0.003));
    checkVec(n, {-1, 0, 0});
    REQUIRE(wallDistance(in, {0, -0.036, 0.001}, 0.005, n, d));
    CHECK(d == Approx(0.004));
    checkVec(n, {0, 1, 0});
    CHECK_FALSE(wallDistance(in, {0, 0, 0.05}, 0.005, n, d));
    CHECK_FALSE(wallDistance(in, {0.03, 0, 0.05}, 0.005, n, d));
    // Beyond the top end, near the rim (0.04, 0, 0.1): offset (-0.003, 0, 0.004).
    REQUIRE(wallDistance(in, {0.037, 0, 0.104}, 0.006, n, d));
    CHECK(d == Approx(0.005));
    checkVec(n, {-0.6, 0, 0.8});
    // Beyond an end on the axis: nothing there (open tube).
    CHECK_FALSE(wallDistance(in, {0, 0, 0.102}, 0.005, n, d));
    CHECK_FALSE(wallDistance(in, {0, 0, -0.002}, 0.005, n, d));
  }
  SECTION("outside") {
    REQUIRE(wallDistance(out, {0.043, 0, 0.05}, 0.005, n, d));
    CHECK(d == Approx(0.003));
    checkVec(n, {1, 0, 0});
    CHECK_FALSE(wallDistance(out, {0.046, 0, 0.05}, 0.005, n, d));
    // Below the base, near the rim (0.04, 0, 0): offset (0.003, 0, -0.004).
    REQUIRE(wallDistance(out, {0.043, 0, -0.004}, 0.006, n, d));
    CHECK(d == Approx(0.005));
    checkVec(n, {0.6, 0, -0.8});
  }
  SECTION("any axis direction") {
    const WallDef x = wall(WallType::cylinder, {1, 2, 3}, {1, 0, 0}, 0.04, 0, 0.1, true);
    REQUIRE(wallDistance(x, {1.05, 2, 3.037}, 0.005, n, d));
    CHECK(d == Approx(0.003));
    checkVec(n, {0, 0, -1});
  }
}

TEST_CASE("rotateVector is a Rodrigues rotation", "[sim][wall]") {
  checkVec(rotateVector({1, 0, 0}, {0, 0, std::numbers::pi / 2}), {0, 1, 0});
  checkVec(rotateVector({0, 0, 1}, {std::numbers::pi / 2, 0, 0}), {0, -1, 0});
  // 120 degrees about (1,1,1) cycles the axes: x -> y -> z -> x.
  const double a = 2 * std::numbers::pi / 3 / std::sqrt(3.0);
  checkVec(rotateVector({1, 2, 3}, {a, a, a}), {3, 1, 2});
  checkVec(rotateVector({1, 2, 3}, {}), {1, 2, 3});
  const Vec3 v{0.3, -1.2, 0.7};
  CHECK(norm(rotateVector(v, {0.1, 0.4, -0.2})) == Approx(norm(v)).epsilon(1e-14));
  // Two rotations about the same axis add.
  checkVec(rotateVector(rotateVector(v, {0, 0.3, 0}), {0, 0.5, 0}), rotateVector(v, {0, 0.8, 0}));
}

TEST_CASE("advanceWall: translation, rotation, segments and the displacement bound", "[sim][wall]") {
  SECTION("translating plane") {
    WallState s;
    s.def = wall(WallType::plane, {0, 0, 0}, {0, 0, 1});
    s.def.motion.push_back({0.0, 1.0, {0.05, 0, 0.1}, {}, {}});
    double moved = 0;
    for (int k = 0; k < 50; ++k) moved += advanceWall(s, k * 0.01, 0.01, 1.0);
    checkVec(s.def.point, {0.025, 0, 0.05}, 1e-14);
    checkVec(s.velocity, {0.05, 0, 0.1});
    checkVec(s.translation, {0.025, 0, 0.05}, 1e-14);
    // The bound is on the surface motion, along the normal for a plane.
    CHECK(moved >= 0.05 - 1e-12);
    // After the segment (t >= 1 s): at rest, no displacement.
    for (int k = 100; k < 110; ++k) CHECK(advanceWall(s, k * 0.01, 0.01, 1.0) == 0.0);
    checkVec(s.velocity, {});
    checkVec(s.def.point, {0.025, 0, 0.05}, 1e-14);
  }
  SECTION("segments are picked at the step midpoint") {
    WallState s;
    s.def = wall(WallType::plane, {0, 0, 0}, {0, 0, 1});
    s.def.motion.push_back({0.0, 1.0, {0, 0, 1}, {}, {}});
    s.def.motion.push_back({1.0, 2.0, {0, 0, -1}, {}, {}});
    for (int k = 0; k < 200; ++k) advanceWall(s, k * 0.01, 0.01, 1.0);
    checkVec(s.def.point, {0, 0, 0}, 1e-12);
  }
  SECTION("disk spinning about its own axis: surface fixed, velocity Omega x r") {
    WallState s;
    s.def = wall(WallType::disk, {0, 0, 0}, {0, 0, 1}, 0.05);
    s.def.motion.push_back({0.0, 10.0, {}, {0, 0, 2.0}, {0, 0, 0}});
    double moved = 0;
    for (int k = 0; k < 100; ++k) moved += advanceWall(s, k * 0.01, 0.01, 1.0);
    CHECK(moved == Approx(0.0).margin(1e-15));
    checkVec(s.def.point, {0, 0, 0});
    checkVec(s.def.normal, {0, 0, 1});
    checkVec(wallVelocityAt(s, {0.03, 0, 0}), {0, 0.06, 0});
    checkVec(wallVelocityAt(s, {0, 0.03, 0.001}), {-0.06, 0, 0});
  }
  SECTION("plane tilting about a horizontal axis") {
    WallState s;
    s.def = wall(WallType::plane, {0, 0, 0}, {0, 0, 1});
    s.def.motion.push_back({0.0, 10.0, {}, {0.1, 0, 0}, {0, 0, 0}});
    double moved = 0;
    for (int k = 0; k < 100; ++k) moved += advanceWall(s, k * 0.01, 0.01, 0.5);
    checkVec(s.def.normal, {0, -std::sin(0.1), std::cos(0.1)}, 1e-12);
    // A point 0.5 m from the axis moved 0.05 m: the bound covers it.
    CHECK(moved >= 0.05 - 1e-12);
  }
  SECTION("the rotation pivot moves with the translation") {
    WallState s;
    s.def = wall(WallType::disk, {0, 0, 0}, {0, 0, 1}, 0.05);
    s.def.motion.push_back({0.0, 10.0, {0.1, 0, 0}, {0, 0, 1.0}, {0, 0, 0}});
    for (int k = 0; k < 100; ++k) advanceWall(s, k * 0.01, 0.01, 1.0);
    checkVec(s.def.point, {0.1, 0, 0}, 1e-12);
    checkVec(wallVelocityAt(s, {0.13, 0, 0}), {0.1, 0.03, 0}, 1e-12);
  }
}
