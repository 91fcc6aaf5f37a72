// Moving walls carry particles: a sphere on a rotating plate goes round with it, a sphere in a
// translating cylinder moves with it. The wall's velocity at the contact point is in the law.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "sim_test_util.h"

using namespace gt_test;

TEST_CASE("a sphere on a rotating plate is carried round with the plate", "[sim][verify][walls]") {
  // The plate (a disk, radius 0.1 m) starts turning at Omega = 2 rad/s about its normal under a
  // sphere at rest 30 mm from the axis. Friction drags the sphere along until it is stuck. Stuck,
  // it needs the centripetal force m Omega^2 r from friction (Omega^2 r = 0.12 m/s^2 < mu_s g) and
  // the torque R m Omega^2 r of that force about its centre is held by the EDEM rolling
  // resistance (limit mu_r m g R, Omega^2 r < mu_r g = 0.98 m/s^2), so it does not roll off.
  const double R = 2.5e-3, r0 = 0.03, Omega = 2.0, g = 9.81;
  const MaterialDef m = softMaterial();
  const double E_star = 1 / (2 * (1 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus);
  const double delta = std::pow(3 * sphereMass(m.density, R) * g / (4 * E_star * std::sqrt(R)), 2.0 / 3.0);
  SimulationDef d = baseDef(1e-5);
  d.gravity = {0, 0, -g};
  d.materials = {m};
  d.interactions = {interaction("soft", "soft", 0.5, 0.1, 0.5)};
  d.spheres = {sphere("soft", {r0, 0, R - delta}, R)};
  WallDef plate;
  plate.name = "plate";
  plate.material = "soft";
  plate.type = WallType::disk;
  plate.point = {0, 0, 0};
  plate.normal = {0, 0, 1};
  plate.radius = 0.1;
  plate.motion.push_back({0.0, 100.0, {}, {0, 0, Omega}, {0, 0, 0}});
  d.walls = {plate};
  Simulation s(d);
  auto angle = [&]() {
    const Vec3 x = s.particles().position[0];
    return std::atan2(x.y, x.x);
  };
  auto radius = [&]() {
    const Vec3 x = s.particles().position[0];
    return std::hypot(x.x, x.y);
  };
  // Transient: 0.2 s. Then one full turn of the plate (pi seconds), with the angle unwrapped.
  s.run(0.2);
  const double t1 = s.time();
  const double a1 = angle();
  double unwrapped = 0, last = a1, r_min = 1, r_max = 0, speed_dev = 0;
  while (s.time() < t1 + std::numbers::pi / Omega * 2 - 0.5 * s.dt()) {
    s.step();
    double a = angle(), step = a - last;
    if (step > std::numbers::pi) step -= 2 * std::numbers::pi;
    if (step < -std::numbers::pi) step += 2 * std::numbers::pi;
    unwrapped += step;
    last = a;
    r_min = std::min(r_min, radius());
    r_max = std::max(r_max, radius());
    const Vec3 v = s.particles().velocity[0];
    speed_dev = std::max(speed_dev, std::abs(std::hypot(v.x, v.y) - Omega * radius()) / (Omega * r0));
  }
  const double plate_turn = Omega * (s.time() - t1);
  INFO("sphere turned " << unwrapped << " rad while the plate turned " << plate_turn << " rad; radius "
                        << r_min << " - " << r_max << " m; speed deviation " << speed_dev);
  GT_REPORT("rotating plate: sphere turned " << unwrapped << " rad vs plate " << plate_turn << " rad ("
                                            << 100 * (unwrapped / plate_turn - 1) << " %), radius " << r_min << " - "
                                            << r_max << " m (start " << r0 << "), lag at 0.2 s " << Omega * t1 - a1
                                            << " rad");
  CHECK(relErr(unwrapped, plate_turn) < 0.02);
  CHECK(r_min > 0.97 * r0);
  CHECK(r_max < 1.03 * r0);
  CHECK(speed_dev < 0.02);
  // The sphere was dragged along by the plate during the transient, not left behind.
  CHECK(a1 > 0);
}

TEST_CASE("a sphere in a translating cylinder moves with it", "[sim][verify][walls]") {
  // A horizontal tube (radius 20 mm, axis x, gravity -z) starts moving at V = (0.05, 0.02, 0)
  // m/s under a sphere resting at its bottom: along its axis, friction drags the sphere; across
  // it, the curved wall pushes it. With EDEM rolling resistance the sphere ends at rest relative
  // to the tube (rolling stopped): its mean velocity over the second half of the run equals V.
  const Vec3 V{0.05, 0.02, 0};
  const double Rc = 0.02, R = 2.5e-3, T = 2.0, g = 9.81;
  const MaterialDef m = softMaterial();
  const double E_star = 1 / (2 * (1 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus);
  const double delta = std::pow(3 * sphereMass(m.density, R) * g / (4 * E_star * std::sqrt(R)), 2.0 / 3.0);
  SimulationDef d = baseDef(1e-5);
  d.gravity = {0, 0, -g};
  d.materials = {m};
  d.interactions = {interaction("soft", "soft", 0.5, 0.1, 0.5)};
  d.spheres = {sphere("soft", {0, 0, -Rc + R - delta}, R)};
  WallDef tube;
  tube.name = "tube";
  tube.material = "soft";
  tube.type = WallType::cylinder;
  tube.point = {-0.1, 0, 0};
  tube.normal = {1, 0, 0};
  tube.radius = Rc;
  tube.length = 0.2;
  tube.inside = true;
  tube.motion.push_back({0.0, 100.0, V, {}, {}});
  d.walls = {tube};
  Simulation s(d);
  s.run(0.5 * T);
  const Vec3 x_half = s.particles().position[0];
  double max_offset = 0;
  while (s.time() < T - 0.5 * s.dt()) {
    s.step();
    const Vec3 axis_point = s.walls()[0].def.point;
    const Vec3 rel = s.particles().position[0] - axis_point;
    max_offset = std::max(max_offset, std::hypot(rel.y, rel.z));
  }
  const Vec3 mean_v = (s.particles().position[0] - x_half) * (1 / (0.5 * T));
  const Vec3 v_end = s.particles().velocity[0];
  INFO("mean velocity (" << mean_v.x << ", " << mean_v.y << ", " << mean_v.z << ") m/s, wall ("
                         << V.x << ", " << V.y << ", 0); final (" << v_end.x << ", " << v_end.y << ", "
                         << v_end.z << "); largest distance from the axis " << max_offset << " m");
  GT_REPORT("translating cylinder: mean velocity (" << mean_v.x << ", " << mean_v.y << ", " << mean_v.z
                                                   << ") vs wall (" << V.x << ", " << V.y << ", 0), |diff|/|V| "
                                                   << norm(mean_v - V) / norm(V));
  CHECK(norm(mean_v - V) < 0.01 * norm(V));
  CHECK(norm(v_end - V) < 0.01 * norm(V));
  CHECK(max_offset < Rc - R + 0.01 * R);
  // The wall did move as defined.
  CHECK(norm(s.walls()[0].def.point - (Vec3{-0.1, 0, 0} + V * T)) < 1e-9);
}

TEST_CASE("a moving plane (piston) hits a sphere at rest: it leaves at (1 + e) V", "[sim][verify][walls]") {
  // The wall's velocity enters the contact law: relative to the piston the sphere arrives at -V
  // and leaves at +e V, so in the ground frame it leaves at (1 + e) V (the wall's mass is infinite).
  const double R = 2.5e-3, V = 0.2;
  for (double e : {0.3, 0.7, 1.0}) {
    SimulationDef d = baseDef(2e-6);
    d.rolling_model = RollingModelKind::none;
    d.materials = {softMaterial()};
    d.interactions = {interaction("soft", "soft", 0.5, 0.0, e)};
    d.spheres = {sphere("soft", {0.01, 0.02, R + 1e-4}, R)};
    WallDef piston = plane("piston", "soft", {0, 0, 0}, {0, 0, 1});
    piston.motion.push_back({0.0, 1.0, {0, 0, V}, {}, {}});
    d.walls = {piston};
    d.expected_impact_speed = V;
    Simulation s(d);
    s.run(0.01);  // 0.5 ms to reach the sphere, a contact of about 0.9 ms
    const double v = s.particles().velocity[0].z;
    const double gap = s.particles().position[0].z - R - s.walls()[0].def.point.z;
    GT_REPORT("piston e " << e << ": sphere leaves at " << v << " m/s vs (1+e)V = " << (1 + e) * V);
    INFO("e " << e << ": sphere velocity " << v << " m/s, analytic " << (1 + e) * V << ", gap " << gap);
    CHECK(gap > 0);  // the contact is over
    CHECK(relErr(v, (1 + e) * V) < 0.01);
  }
}

TEST_CASE("the force on a wall is what the particles exert: a resting sphere's weight", "[sim][verify][walls]") {
  const double R = 2.5e-3, g = 9.81;
  const MaterialDef m = softMaterial();
  const double mass = sphereMass(m.density, R);
  SimulationDef d = baseDef(1e-5);
  d.gravity = {0, 0, -g};
  d.materials = {m};
  d.interactions = {interaction("soft", "soft", 0.5, 0.1, 0.3)};
  const Vec3 x0{0.02, -0.01, R};
  d.spheres = {sphere("soft", x0, R)};
  d.walls = {plane("floor", "soft", {0, 0, 0}, {0, 0, 1}), plane("side", "soft", {-0.05, 0, 0}, {1, 0, 0})};
  Simulation s(d);
  s.run(0.1);
  const WallForceHistory& floor = s.wallForces()[0];
  REQUIRE(floor.time.size() >= 99);
  CHECK(floor.time[1] - floor.time[0] == Approx(1e-3));  // 1 kHz load cell
  const Vec3 f = floor.force.back(), t = floor.torque.back();
  INFO("floor force (" << f.x << ", " << f.y << ", " << f.z << ") N, weight " << mass * g << " N");
  CHECK(f.z == Approx(-mass * g).epsilon(1e-6));
  CHECK(std::abs(f.x) + std::abs(f.y) < 1e-9 * mass * g);
  // Torque about the wall's point (the origin): (x0, y0, 0) x (0, 0, -m g) = (-y0 m g, x0 m g, 0).
  CHECK(t.x == Approx(-x0.y * mass * g).epsilon(1e-4));
  CHECK(t.y == Approx(x0.x * mass * g).epsilon(1e-4));
  // The side wall is not touched.
  CHECK(norm(s.wallForces()[1].force.back()) == 0.0);
}
