// Triangle-mesh walls in the engine: a flat mesh acts exactly like a plane, a sphere rolling
// across the triangles' shared edges feels no bump, and a moving mesh carries particles.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "graintwin/sim/mesh/mesh_generators.h"
#include "graintwin/sim/simulation.h"

using namespace graintwin;
using namespace graintwin::sim;

namespace {

constexpr double kR = 2.5e-3;

SimulationDef base() {
  SimulationDef d;
  d.dt = 1e-5;
  d.end_time = 1;
  d.domain_min = {-0.1, -0.1, -0.1};
  d.domain_max = {0.1, 0.1, 0.1};
  d.rolling_model = RollingModelKind::edem;
  d.materials = {{"grain", 1e7, 0.35, 1430}, {"steel", 2e11, 0.3, 7800}};
  d.interactions = {{"grain", "grain", 0.5, 0.1, 0.5}, {"grain", "steel", 0.5, 0.05, 0.6}};
  return d;
}

MeshWallDef flatMesh(int divisions) {
  MeshWallDef m;
  m.name = "floor";
  m.material = "steel";
  m.mesh = std::make_shared<const TriangleMesh>(
      makeRectangleMesh({0, 0, 0}, {0.05, 0, 0}, {0, 0.05, 0}, {0, 0, 1}, divisions, divisions));
  return m;
}

WallDef floorPlane() {
  WallDef w;
  w.name = "floor";
  w.material = "steel";
  w.normal = {0, 0, 1};
  return w;
}

}  // namespace

TEST_CASE("a sphere on a flat mesh moves exactly as on a plane", "[sim][mesh]") {
  // Dropped obliquely with spin: it bounces, slides, then rolls across many triangle edges and
  // the shared vertices of the 8 x 8 mesh.
  SimulationDef on_plane = base(), on_mesh = base();
  const SphereDef sphere{"grain", {-0.021, -0.013, 0.004}, kR, {0.35, 0.2, -0.4}, {0, 0, 30}, false};
  on_plane.spheres = {sphere};
  on_mesh.spheres = {sphere};
  on_plane.walls = {floorPlane()};
  on_mesh.meshes = {flatMesh(8)};
  Simulation a(on_plane), b(on_mesh);
  double worst_force = 0, scale = 0;
  for (int k = 0; k < 15000; ++k) {
    a.step();
    b.step();
  }
  const auto& fa = a.wallForces()[0];
  const auto& fb = b.wallForces()[0];
  REQUIRE(fa.force.size() == fb.force.size());
  for (size_t k = 0; k < fa.force.size(); ++k) {
    worst_force = std::max(worst_force, norm(fa.force[k] - fb.force[k]));
    scale = std::max(scale, norm(fa.force[k]));
  }
  CHECK(scale > 0);
  CHECK(worst_force <= 1e-9 * scale);
  const Vec3 xa = a.particles().position[0], xb = b.particles().position[0];
  CHECK(norm(xa - xb) <= 1e-9 * norm(xa - sphere.position));
  CHECK(norm(a.particles().velocity[0] - b.particles().velocity[0]) <= 1e-9 * norm(sphere.velocity));
  // It really crossed edges: it travelled several triangle widths.
  CHECK(norm(xa - sphere.position) > 0.02);
}

TEST_CASE("a sphere rolling across shared mesh edges feels no bump", "[sim][mesh]") {
  SimulationDef d = base();
  d.meshes = {flatMesh(20)};  // 5 mm triangles: edges every few mm
  // Resting on the mesh (at the static overlap), rolling at 0.2 m/s along a diagonal.
  const double m = 1430 * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  const double E_star = effectiveYoungsModulus(1e7, 0.35, 2e11, 0.3);
  const double overlap = std::pow(m * 9.81 / (4.0 / 3.0 * E_star * std::sqrt(kR)), 2.0 / 3.0);
  const Vec3 v{0.2 / std::sqrt(2.0), 0.2 / std::sqrt(2.0), 0};
  const Vec3 w = cross(Vec3{0, 0, 1}, v) / kR;  // rolling without slip
  d.spheres = {{"grain", {-0.03, -0.03, kR - overlap}, kR, v, w, false}};
  d.interactions[1].rolling_friction = 0;
  d.wall_force_sampling = WallForceSampling::sample;
  d.wall_record_interval = 1e-5;
  Simulation s(d);
  s.run(0.01);  // settle the tiny vertical oscillation
  const size_t from = s.wallForces()[0].force.size();
  s.run(0.3);
  const auto& h = s.wallForces()[0].force;
  double worst = 0;
  // The floor carries the weight: the force on it is -m g.
  for (size_t k = from; k < h.size(); ++k) worst = std::max(worst, std::abs(-h[k].z / (m * 9.81) - 1));
  CHECK(worst < 1e-3);  // the normal force stays the weight: no jolt at the edges
  CHECK(s.particles().position[0].x > 0.0);  // it crossed the middle of the mesh
}

TEST_CASE("a rotating drum mesh carries a sphere round with it", "[sim][mesh]") {
  SimulationDef d = base();
  d.gravity = {0, 0, 0};
  d.domain_min = {-0.1, -0.1, -0.1};
  MeshWallDef drum;
  drum.name = "drum";
  drum.material = "steel";
  drum.mesh = std::make_shared<const TriangleMesh>(makeDrumMesh(0.04, 0.03, 96, 3, 4, true));
  // Drum axis along y (rotate the mesh's z axis onto y), turning at 2 rad/s.
  drum.orientation = Quaternion::fromAxisAngle({1, 0, 0}, -std::numbers::pi / 2);
  drum.translation = {0, 0, 0};
  drum.motion = {{0, 10, {}, {0, 2.0, 0}, {0, 0, 0}}};
  d.meshes = {drum};
  d.interactions[1].static_friction = 1.0;
  // A sphere pressed against the wall by a small outward velocity.
  d.spheres = {{"grain", {0.037, 0.015, 0}, kR, {0.01, 0, 0}, {}, false}};
  d.gravity = {0.5, 0, 0};  // holds it against the wall at x = +R
  Simulation s(d);
  s.run(0.6);
  // It follows the wall: its angular position about the axis advanced with the drum.
  const Vec3 x = s.particles().position[0];
  const double angle = std::atan2(-x.z, x.x);  // rotation about +y takes +x towards -z
  INFO("sphere at " << x.x << ", " << x.y << ", " << x.z);
  CHECK(std::hypot(x.x, x.z) > 0.034);
  CHECK(angle > 0.2);
}
