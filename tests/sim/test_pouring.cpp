// Pouring: rain particles into a container, settle, and measure the loose bulk density.
#include <catch2/catch.hpp>
#include <cmath>

#include "graintwin/sim/bulk_density.h"
#include "graintwin/sim/mesh/mesh_generators.h"
#include "graintwin/sim/simulation.h"

using namespace graintwin;
using namespace graintwin::sim;

namespace {

constexpr double kRadius = 2e-3, kDensity = 1430, kTube = 0.02;

SimulationDef pourIntoTube(size_t count, double rate, std::uint64_t seed) {
  SimulationDef d;
  d.dt = 1e-5;
  d.end_time = 0.6;
  d.seed = seed;
  d.domain_min = {-0.05, -0.05, -0.01};
  d.domain_max = {0.05, 0.05, 0.2};
  d.materials = {{"grain", 1e7, 0.35, kDensity}, {"perspex", 3e9, 0.35, 1190}};
  d.interactions = {{"grain", "grain", 0.5, 0.05, 0.5}, {"grain", "perspex", 0.4, 0.05, 0.5}};
  PourDef pour;
  pour.material = "grain";
  pour.count = count;
  pour.size.radius = kRadius;
  pour.region = PourRegion::cylinder;
  pour.center = {0, 0, 0.09};
  pour.radius = kTube - 1.5 * kRadius;
  pour.height = 0.05;
  pour.rate = rate;
  pour.interval = 0.01;
  pour.velocity = {0, 0, -0.5};
  d.pours = {pour};
  WallDef floor;
  floor.name = "floor";
  floor.material = "perspex";
  floor.normal = {0, 0, 1};
  WallDef tube;
  tube.name = "tube";
  tube.material = "perspex";
  tube.type = WallType::cylinder;
  tube.point = {0, 0, 0};
  tube.normal = {0, 0, 1};
  tube.radius = kTube;
  tube.length = 0.15;
  tube.inside = true;
  d.walls = {floor, tube};
  return d;
}

double largestOverlap(const Simulation& s) {
  const ParticleArrays& p = s.particles();
  double worst = 0;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j)
      worst = std::max(worst, p.radius[i] + p.radius[j] - norm(p.position[i] - p.position[j]));
  return worst;
}

}  // namespace

TEST_CASE("pouring places particles at the set rate without overlaps, reproducibly", "[sim][pour]") {
  SimulationDef def = pourIntoTube(600, 20000, 7);
  // Injected fast enough that each event's particles have left most of the region by the next
  // event, so every event places its full share.
  def.pours[0].velocity = {0, 0, -2.0};
  def.pours[0].attempts = 200;
  Simulation s(def);
  s.step();  // first insertion event: rate x interval = 200 particles
  CHECK(s.particles().size() == 200);
  CHECK(largestOverlap(s) <= 0);
  s.run(0.0105);
  CHECK(s.particles().size() == 400);
  s.run(0.05);
  CHECK(s.particles().size() == 600);
  CHECK(s.pourStates()[0].done);
  // Same seed, same state; another seed, another state.
  Simulation again(def);
  again.run(0.05);
  CHECK(again.stateHash().value() == s.stateHash().value());
  Simulation other(pourIntoTube(600, 20000, 8));
  other.run(0.05);
  CHECK(other.stateHash().value() != s.stateHash().value());
}

TEST_CASE("a poured and settled fill has a loose random packing's bulk density", "[sim][pour][slow]") {
  SimulationDef def = pourIntoTube(900, 30000, 3);
  def.rest_kinetic_energy = 900 * 0.5 * (kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3)) * 1e-4;
  def.rest_min_time = 0.15;
  Simulation s(def);
  s.run(def.end_time);
  REQUIRE(s.particles().size() == 900);
  CHECK(s.atRest());
  ContainerRegion tube;
  tube.cylinder = true;
  tube.base_center = {0, 0, 0};
  tube.radius = kTube;
  const BulkDensity bulk = measureBulkDensity(s, tube);
  CHECK(bulk.mass == Approx(900 * kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3)));
  // Frictional spheres pour to a solid fraction between random loose (~0.55) and random close
  // (0.64) packing; the tube wall lowers it (a wall layer is looser): accept 0.50 - 0.64.
  const double fraction = bulk.density / kDensity;
  INFO("solid fraction " << fraction << ", fill height " << bulk.fill_height);
  CHECK(fraction > 0.50);
  CHECK(fraction < 0.64);
  WARN("poured solid fraction " << fraction << " (bulk density " << bulk.density << " kg/m^3, fill height " << bulk.fill_height * 1e3 << " mm, " << bulk.columns << " columns)");
}

TEST_CASE("pouring all at once into too small a region is refused", "[sim][pour]") {
  SimulationDef def = pourIntoTube(5000, 0, 1);
  def.pours[0].height = 0.01;
  Simulation s(def);
  CHECK_THROWS_WITH(s.step(), Catch::Contains("pour[0].count") && Catch::Contains("could place only"));
}

TEST_CASE("pouring fills the inside of a closed mesh, never its outside", "[sim][pour][mesh]") {
  SimulationDef d = pourIntoTube(400, 0, 5);
  d.walls.clear();
  MeshWallDef drum;
  drum.name = "drum";
  drum.material = "perspex";
  drum.mesh = std::make_shared<const TriangleMesh>(makeDrumMesh(0.03, 0.03, 48, 4, 3, true));
  d.meshes = {drum};
  d.pours[0].region = PourRegion::mesh;
  d.pours[0].mesh = "drum";
  d.pours[0].velocity = {};
  Simulation s(d);
  s.step();
  REQUIRE(s.particles().size() == 400);
  for (size_t i = 0; i < s.particles().size(); ++i) {
    const Vec3 x = s.particles().position[i];
    const double r = s.particles().radius[i];
    CHECK(std::hypot(x.x, x.y) + r < 0.03 + 1e-6);  // the facets' corners lie on the circle
    CHECK(x.z - r > -1e-6);
    CHECK(x.z + r < 0.03 + 1e-6);
  }
  CHECK(largestOverlap(s) <= 0);
  // Placed clear of the facets: the drum felt no contact in the first step.
  CHECK(norm(s.wallForces()[0].force.back()) == 0);
  // An open mesh has no inside.
  d.meshes[0].mesh = std::make_shared<const TriangleMesh>(makeCylinderMesh(0.03, 0.03, 48, 4, true));
  CHECK_THROWS_WITH(Simulation(d), Catch::Contains("is not closed"));
}

TEST_CASE("a crowded pour keeps the size distribution: unplaced sizes wait for the next event",
          "[sim][pour]") {
  SimulationDef def = pourIntoTube(300, 60000, 9);
  auto& size = def.pours[0].size;
  size.kind = SizeDistributionDef::Kind::discrete;
  size.radii = {1.5e-3, 3e-3};
  size.fractions = {0.5, 0.5};
  def.pours[0].height = 0.006;  // a thin region: most of an event's 600 sizes find no room
  def.pours[0].attempts = 5;
  Simulation s(def);
  s.run(0.25);
  REQUIRE(s.particles().size() == 300);
  size_t large = 0;
  for (double r : s.particles().radius) large += r > 2e-3;
  CHECK(large == 150);  // exactly the fractions asked for, although the large ones fail more
}
