// Particles leaving the domain or entering a sink are deleted and counted, and the run goes on:
// the count is conserved (deleted + remaining = inserted), the deleted mass is the mass of the
// particles gone, and the run stays thread-count independent and resumable bit-identically.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>

#include "sim_test_util.h"

using namespace gt_test;

namespace {

constexpr size_t kSpheres = 640;  // above the count below which the loops run on one thread

// Spheres rained onto a small disk: most roll off it and fall out through the domain's floor,
// those on the -x side through a sink first.
SimulationDef spillingDisk(int threads, bool with_sink) {
  SimulationDef d = baseDef(2e-5);
  d.gravity = {0, 0, -9.81};
  d.threads = threads;
  d.rolling_model = RollingModelKind::edem;
  d.leaving_domain = LeavingDomain::remove;
  d.materials = {softMaterial(), material("steel", 2e8, 0.3, 7800)};
  d.interactions = {interaction("soft", "soft", 0.5, 0.1, 0.5),
                    interaction("soft", "steel", 0.3, 0.05, 0.5)};
  LatticeFillDef fill;
  fill.material = "soft";
  fill.count = kSpheres;
  fill.size.kind = SizeDistributionDef::Kind::uniform;
  fill.size.min_radius = 2e-3;
  fill.size.max_radius = 3e-3;
  fill.region_min = {-0.025, -0.025, 0.004};
  fill.region_max = {0.025, 0.025, 0.2};
  fill.velocity_jitter = 0.3;
  d.fills = {fill};
  d.domain_min = {-0.04, -0.04, -0.012};
  d.domain_max = {0.04, 0.04, 0.25};
  WallDef disk = plane("disk", "steel", {0, 0, 0}, {0, 0, 1});
  disk.type = WallType::disk;
  disk.radius = 0.02;
  d.walls = {disk};
  if (with_sink) d.sinks = {SinkDef{"tray", {-0.04, -0.04, -0.012}, {0, 0.04, -0.006}}};
  return d;
}

std::map<std::int64_t, double> massById(const Simulation& s) {
  std::map<std::int64_t, double> m;
  for (size_t i = 0; i < s.particles().size(); ++i) m[s.particles().id[i]] = s.particles().mass[i];
  return m;
}

}  // namespace

TEST_CASE("particles leaving the domain or entering a sink are deleted and counted",
          "[sim][deletion]") {
  Simulation one(spillingDisk(1, true)), two(spillingDisk(2, true));
  const std::map<std::int64_t, double> inserted = massById(one);
  REQUIRE(inserted.size() == kSpheres);
  std::int64_t seen = 0;
  // 0.15 s: the first spheres are deleted after ~0.06 s; both kinds of deletion happen, and some
  // stay on the disk.
  for (int k = 0; k < 7500; ++k) {
    one.step();
    two.step();
    const DeletionCount total = one.deletedTotal();
    // Conserved at every step, not only at the end.
    if (total.particles != seen) {
      REQUIRE(total.particles + static_cast<std::int64_t>(one.particles().size()) ==
              static_cast<std::int64_t>(kSpheres));
      seen = total.particles;
    }
  }
  const DeletionCount total = one.deletedTotal();
  INFO("deleted " << total.particles << " (domain " << one.deletions()[0].particles << ", tray "
                  << one.deletions()[1].particles << "), remaining " << one.particles().size());
  CHECK(one.deletions()[0].particles > 20);
  CHECK(one.deletions()[1].particles > 20);
  CHECK(one.particles().size() > 50);
  CHECK(total.particles + one.particles().size() == kSpheres);
  CHECK(total.clumps == 0);
  // The deleted mass is the mass of the ids gone.
  const std::map<std::int64_t, double> left = massById(one);
  double gone = 0;
  for (const auto& [id, mass] : inserted)
    if (!left.count(id)) gone += mass;
  CHECK(total.mass == Approx(gone).epsilon(1e-12));
  // Two threads: the same state and the same counts.
  CHECK(two.stateHash().value() == one.stateHash().value());
  CHECK(two.deletions()[0].particles == one.deletions()[0].particles);
  CHECK(two.deletions()[1].particles == one.deletions()[1].particles);
  CHECK(two.deletedTotal().mass == total.mass);
  // No particle is left outside the domain or in the sink.
  for (const Vec3& x : one.particles().position) {
    CHECK(x.z > -0.012);
    CHECK_FALSE((x.x < 0 && x.z < -0.006));
  }
}

TEST_CASE("without deletion a particle leaving the domain still stops the run", "[sim][deletion]") {
  SimulationDef d = spillingDisk(1, false);
  d.leaving_domain = LeavingDomain::stop;
  Simulation s(d);
  CHECK_THROWS_WITH(s.run(0.15), Catch::Contains("left the domain"));
}

TEST_CASE("clumps leave whole, and a resumed run deletes the same particles",
          "[sim][deletion][checkpoint]") {
  SimulationDef d = spillingDisk(1, true);
  ClumpShapeDef pair;
  pair.name = "pair";
  pair.members = {{{-1e-3, 0, 0}, 1.5e-3}, {{1e-3, 0, 0}, 1.5e-3}};
  d.shapes = {pair};
  LatticeFillDef clumps = d.fills[0];
  clumps.shape = "pair";
  clumps.count = 100;
  clumps.size = SizeDistributionDef{};
  clumps.size.radius = 2e-3;
  clumps.region_min.z = 0.21;
  clumps.region_max.z = 0.245;
  d.fills[0].count = 300;
  d.fills[0].region_max.z = 0.2;
  d.fills.push_back(clumps);
  const std::string path =
      (std::filesystem::temp_directory_path() / "graintwin_deletion_resume.chk").string();
  Simulation whole(d);
  const size_t inserted = whole.particles().size();
  REQUIRE(inserted == 300 + 2 * 100);
  whole.run(0.3);
  Simulation first(d);
  first.run(0.15);
  first.saveCheckpoint(path, "fp");
  Simulation second(d);
  second.loadCheckpoint(path, "fp");
  second.run(0.3);
  std::filesystem::remove(path);
  const DeletionCount total = whole.deletedTotal();
  INFO("deleted " << total.particles << " particles, " << total.clumps << " clumps");
  CHECK(total.clumps > 5);
  CHECK(static_cast<size_t>(total.particles) + whole.particles().size() == inserted);
  CHECK(whole.bodies().size() + static_cast<size_t>(total.clumps) == 100);
  // Every member of a remaining clump remains.
  std::map<std::int32_t, int> members;
  for (std::int32_t b : whole.particles().body)
    if (b >= 0) ++members[b];
  CHECK(members.size() == whole.bodies().size());
  for (const auto& [body, count] : members) CHECK(count == 2);
  CHECK(second.stateHash().value() == whole.stateHash().value());
  CHECK(second.deletedTotal().particles == total.particles);
  CHECK(second.deletedTotal().clumps == total.clumps);
  CHECK(second.deletedTotal().mass == total.mass);
}
