// Liquid bridges on mesh walls: the same gap, rupture and history rules as on plane walls. A
// bridge formed in contact with a flat STL pulls across the gap as Willett's formula says, lets
// go at the rupture distance and does not form again without contact; a sphere pulled off the
// mesh leaves at the speed it leaves the equivalent plane at.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "graintwin/sim/contact/capillary_willett.h"
#include "graintwin/sim/mesh/mesh_generators.h"
#include "sim_test_util.h"

using namespace gt_test;

namespace {

constexpr double kR = 2.5e-3, kGamma = 0.072, kTheta = 0.3, kVolume = 2e-10;

// One sphere touching a floor (a plane, or a flat 6 x 6 mesh), no gravity, a capillary bridge.
SimulationDef touchingFloor(bool mesh) {
  SimulationDef d = baseDef(5e-7);
  d.domain_min = {-0.05, -0.05, -0.05};
  d.domain_max = {0.05, 0.05, 0.05};
  d.rolling_model = RollingModelKind::none;
  d.cohesion_model = CohesionModelKind::capillary;
  d.materials = {material("grain", 2.43e9, 0.35, 1430), material("plate", 2.43e9, 0.35, 7800)};
  InteractionDef wall = interaction("grain", "plate", 0.5, 0, 0.3);
  wall.surface_tension = kGamma;
  wall.contact_angle = kTheta;
  wall.bridge_volume = kVolume;
  d.interactions = {interaction("grain", "grain", 0.5, 0, 0.5), wall};
  d.interactions[0].surface_tension = 0;  // no bridges between grains here
  d.spheres = {sphere("grain", {0.0013, -0.0021, kR * 0.9999}, kR)};
  d.wall_force_sampling = WallForceSampling::sample;  // every step's force on the floor
  d.wall_record_interval = d.dt;
  if (mesh) {
    MeshWallDef m;
    m.name = "floor";
    m.material = "plate";
    m.mesh = std::make_shared<const TriangleMesh>(
        makeRectangleMesh({0, 0, 0}, {0.02, 0, 0}, {0, 0.02, 0}, {0, 0, 1}, 6, 6));
    d.meshes = {m};
  } else {
    d.walls = {plane("floor", "plate", {0, 0, 0}, {0, 0, 1})};
  }
  return d;
}

// Moves the sphere (at rest) to `gap` [m] above the floor and takes one step: the force then
// acting on it [N, z], and the gap it was computed at [m].
std::pair<double, double> forceAtGap(Simulation& s, double gap) {
  s.mutableParticles().position[0].z = kR + gap;
  s.mutableParticles().velocity[0] = {};
  s.step();
  return {s.particles().force[0].z, s.particles().position[0].z - kR};
}

}  // namespace

TEST_CASE("a bridge on a flat mesh pulls across the gap as Willett's formula says",
          "[sim][mesh][cohesion]") {
  const double rupture = capillaryRuptureDistance(kTheta, kVolume);
  for (const bool mesh : {false, true}) {
    INFO((mesh ? "mesh" : "plane"));
    Simulation s(touchingFloor(mesh));  // in contact: the bridge forms
    for (double share : {0.1, 0.5, 0.9}) {
      const auto [force, gap] = forceAtGap(s, share * rupture);
      const double willett = capillaryBridgeForce(kGamma, kTheta, 2 * kR, kVolume, gap);
      INFO("gap " << share << " S_c: " << force << " N, Willett " << -willett << " N");
      CHECK(gap == Approx(share * rupture).epsilon(1e-6));
      CHECK(force == Approx(-willett).epsilon(1e-12));
      // The floor feels the reaction.
      CHECK(s.wallForces()[0].force.back().z == Approx(willett).epsilon(1e-12));
    }
    // Beyond the rupture distance it lets go, and back within it no bridge forms without contact.
    CHECK(forceAtGap(s, 1.01 * rupture).first == 0);
    CHECK(forceAtGap(s, 0.5 * rupture).first == 0);
    // Touching again forms a new one.
    forceAtGap(s, -1e-4 * kR);
    CHECK(forceAtGap(s, 0.5 * rupture).first ==
          Approx(-capillaryBridgeForce(kGamma, kTheta, 2 * kR, kVolume, 0.5 * rupture))
              .epsilon(1e-5));
  }
}

TEST_CASE("a sphere pulled off a flat mesh leaves at the speed it leaves a plane at",
          "[sim][mesh][cohesion]") {
  // Resting in its bridge's pull, then launched upwards at 0.2 m/s: the bridge decelerates it
  // across the gap until it ruptures.
  double leave_speed[2] = {0, 0};
  for (const bool mesh : {false, true}) {
    Simulation rest(touchingFloor(mesh));
    rest.run(0.002);
    SimulationDef launch = touchingFloor(mesh);
    launch.spheres[0].position = rest.particles().position[0];
    launch.spheres[0].velocity = {0, 0, 0.2};
    Simulation s(launch);
    s.run(0.004);  // ~0.8 mm: past the rupture distance (~0.7 mm)
    CHECK(s.particles().position[0].z - kR > capillaryRuptureDistance(kTheta, kVolume));
    CHECK(s.particles().force[0] == Vec3{});
    leave_speed[mesh ? 1 : 0] = s.particles().velocity[0].z;
  }
  INFO("plane " << leave_speed[0] << " m/s, mesh " << leave_speed[1] << " m/s");
  CHECK(leave_speed[0] < 0.199);  // the bridge held it back
  CHECK(leave_speed[1] == Approx(leave_speed[0]).epsilon(1e-9));
}

TEST_CASE("a run resumed while a mesh bridge holds ends bit-identically",
          "[sim][mesh][cohesion][checkpoint]") {
  // Launched off the mesh as above, saved at 1.5 ms (the sphere ~0.3 mm above the mesh, its
  // bridge pulling), resumed and run on past the rupture.
  SimulationDef launch = touchingFloor(true);
  launch.spheres[0].velocity = {0, 0, 0.2};
  const std::string path =
      (std::filesystem::temp_directory_path() / "graintwin_mesh_bridge_resume.chk").string();
  Simulation whole(launch);
  whole.run(0.004);
  Simulation first(launch);
  first.run(0.0015);
  const double gap = first.particles().position[0].z - kR;
  REQUIRE(gap > 0);
  REQUIRE(gap < capillaryRuptureDistance(kTheta, kVolume));
  REQUIRE(first.particles().force[0].z < 0);  // the bridge pulls
  first.saveCheckpoint(path, "fp");
  Simulation second(launch);
  second.loadCheckpoint(path, "fp");
  second.run(0.004);
  std::filesystem::remove(path);
  CHECK(second.stateHash().value() == whole.stateHash().value());
  CHECK(second.particles().velocity[0].z < 0.199);
}

TEST_CASE("a poured sphere's bridge from moisture reaches across a mesh's gap",
          "[sim][mesh][cohesion][pour]") {
  // The bridge volume from a moisture content (not given), the sphere poured (not placed): the
  // range of action must come from the pour's sizes. It lands, its bridge forms, and held at
  // half the rupture distance it feels its weight and Willett's pull for that volume.
  for (const bool mesh : {false, true}) {
    INFO((mesh ? "mesh" : "plane"));
    SimulationDef d = touchingFloor(mesh);
    d.gravity = {0, 0, -9.81};
    d.spheres.clear();
    d.interactions[1].bridge_volume = 0;
    d.interactions[1].moisture_content = 0.1;
    PourDef pour;
    pour.material = "grain";
    pour.count = 1;
    pour.size.radius = kR;
    pour.region_min = {0.001, 0.001, kR + 2e-4};
    pour.region_max = {0.002, 0.002, kR + 3e-4};
    d.pours = {pour};
    Simulation s(d);
    s.run(0.02);  // landed and at rest on its bridge
    REQUIRE(s.particles().size() == 1);
    const InteractionDef& wet = d.interactions[1];
    const double solid = 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
    const double volume = bridgeVolumeFromMoisture(solid, 0.0, 1430, wet.liquid_density,
                                                   wet.moisture_content, wet.bridges_per_particle);
    const double rupture = capillaryRuptureDistance(kTheta, volume);
    const auto [force, gap] = forceAtGap(s, 0.5 * rupture);
    const double weight = s.particles().mass[0] * 9.81;
    CHECK(
        force ==
        Approx(-weight - capillaryBridgeForce(kGamma, kTheta, 2 * kR, volume, gap)).epsilon(1e-9));
  }
}
