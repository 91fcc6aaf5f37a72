// Walls and meshes removed at a given time: they act in every force pass before the stated step
// and in none from it on, whatever their kind, and a resumed run removes them alike.
#include <catch2/catch.hpp>

#include <filesystem>

#include "graintwin/sim/mesh/mesh_generators.h"
#include "sim_test_util.h"

using namespace gt_test;

namespace {

constexpr double kR = 2.5e-3, kDt = 1e-5;
constexpr std::int64_t kRemovalStep = 1234;
// Half a step off the step's time: it rounds to kRemovalStep.
constexpr double kRemoveAt = (kRemovalStep + 0.4) * kDt;

// One sphere resting on a support (a plane, or a flat mesh) under gravity.
SimulationDef restingSphere(bool mesh) {
  SimulationDef d = baseDef(kDt);
  d.gravity = {0, 0, -9.81};
  d.domain_min = {-0.1, -0.1, -0.1};
  d.domain_max = {0.1, 0.1, 0.1};
  d.rolling_model = RollingModelKind::none;
  d.materials = {softMaterial(), material("steel", 2e11, 0.3, 7800)};
  d.interactions = {interaction("soft", "soft", 0.5, 0, 0.5),
                    interaction("soft", "steel", 0.5, 0, 0.5)};
  d.spheres = {sphere("soft", {0.001, 0.002, kR * 0.999}, kR)};
  d.wall_force_sampling = WallForceSampling::sample;
  d.wall_record_interval = kDt;
  if (mesh) {
    MeshWallDef m;
    m.name = "support";
    m.material = "steel";
    m.mesh = std::make_shared<const TriangleMesh>(
        makeRectangleMesh({0, 0, 0}, {0.02, 0, 0}, {0, 0.02, 0}, {0, 0, 1}, 4, 4));
    m.remove_at = kRemoveAt;
    d.meshes = {m};
  } else {
    d.walls = {plane("support", "steel", {0, 0, 0}, {0, 0, 1})};
    d.walls[0].remove_at = kRemoveAt;
  }
  return d;
}

bool supportRemoved(const Simulation& s) {
  return s.walls().empty() ? s.meshes()[0].removed : s.walls()[0].removed;
}

}  // namespace

TEST_CASE("a plane or a mesh removed at a given time is gone from exactly that step",
          "[sim][walls][removal]") {
  for (const bool mesh : {false, true}) {
    INFO((mesh ? "mesh" : "plane"));
    Simulation s(restingSphere(mesh));
    REQUIRE(removalStep(kRemoveAt, kDt) == kRemovalStep);
    const double weight = s.particles().mass[0] * 9.81;
    while (s.stepCount() < kRemovalStep - 1) s.step();
    // Up to the step before: the support carries the sphere (its weight, within the damping).
    CHECK_FALSE(supportRemoved(s));
    CHECK(s.wallForces()[0].force.back().z == Approx(-weight).epsilon(0.05));
    CHECK(std::abs(s.particles().force[0].z) < 0.05 * weight);
    s.step();  // the removal step
    CHECK(s.stepCount() == kRemovalStep);
    CHECK(supportRemoved(s));
    CHECK(s.wallForces()[0].force.back() == Vec3{});
    // From it on the sphere feels its weight alone, exactly, and falls freely.
    CHECK(s.particles().force[0] == Vec3{0, 0, -weight});
    const double vz = s.particles().velocity[0].z;
    for (int k = 0; k < 500; ++k) s.step();
    CHECK(s.particles().velocity[0].z == Approx(vz - 9.81 * 500 * kDt).epsilon(1e-9));
    CHECK(s.wallForces()[0].force.back() == Vec3{});
  }
}

TEST_CASE("a tube removed at a given time lets a sphere through it", "[sim][walls][removal]") {
  // No gravity: a sphere moving outwards at 0.1 m/s from the axis of a tube of radius 10 mm
  // reaches it at t ~ (10 - 2.5) mm / 0.1 m/s = 75 ms. Removed at 50 ms, the sphere crosses the
  // tube's radius at its speed unchanged; kept, it bounces back.
  for (const bool removed : {false, true}) {
    SimulationDef d = baseDef(kDt);
    d.domain_min = {-0.1, -0.1, -0.1};
    d.domain_max = {0.1, 0.1, 0.1};
    d.rolling_model = RollingModelKind::none;
    d.materials = {softMaterial()};
    d.interactions = {interaction("soft", "soft", 0.5, 0, 0.5)};
    d.spheres = {sphere("soft", {0, 0, 0.01}, kR, {0.1, 0, 0})};
    WallDef tube;
    tube.name = "tube";
    tube.material = "soft";
    tube.type = WallType::cylinder;
    tube.normal = {0, 0, 1};
    tube.radius = 0.01;
    tube.length = 0.02;
    tube.remove_at = removed ? 0.05 : 0.0;
    d.walls = {tube};
    Simulation s(d);
    s.run(0.12);
    INFO("removed: " << removed);
    if (removed) {
      CHECK(s.particles().velocity[0].x == 0.1);
      CHECK(s.particles().position[0].x == Approx(0.1 * 0.12).epsilon(1e-9));
    } else {
      CHECK(s.particles().velocity[0].x < -0.04);  // bounced (restitution 0.5)
    }
  }
}

TEST_CASE("a resumed run removes the wall at the same step, bit-identically",
          "[sim][walls][removal][checkpoint]") {
  const std::string path =
      (std::filesystem::temp_directory_path() / "graintwin_removal_resume.chk").string();
  for (const bool mesh : {false, true}) {
    Simulation whole(restingSphere(mesh));
    whole.run(2000 * kDt);
    Simulation first(restingSphere(mesh));
    first.run(1000 * kDt);
    first.saveCheckpoint(path, "fp");
    Simulation second(restingSphere(mesh));
    second.loadCheckpoint(path, "fp");
    second.run(2000 * kDt);
    CHECK(supportRemoved(second));
    CHECK(second.stateHash().value() == whole.stateHash().value());
    // Saved after the removal: loaded as removed.
    second.saveCheckpoint(path, "fp");
    Simulation third(restingSphere(mesh));
    third.loadCheckpoint(path, "fp");
    CHECK(supportRemoved(third));
  }
  std::filesystem::remove(path);
}

TEST_CASE("a removal time below half a time step is refused", "[sim][walls][removal]") {
  SimulationDef d = restingSphere(false);
  d.walls[0].remove_at = 0.3 * kDt;
  CHECK_THROWS_WITH(validate(d), Catch::Contains("wall[0].remove_at_s") &&
                                     Catch::Contains("at least half a time step"));
  d.walls[0].remove_at = -1;
  CHECK_THROWS_WITH(validate(d), Catch::Contains("wall[0].remove_at_s"));
}
