// Determinism: the same state hash after N steps with 1 and with 2 threads, for several hundred
// polydisperse spheres settling in a box with friction and rolling resistance (EDEM, CDT, EPSD).
#include <catch2/catch.hpp>

#include <optional>

#include "sim_test_util.h"

using namespace gt_test;

namespace {

SimulationDef settlingBox(RollingModelKind model, int threads) {
  const double L = 0.05;
  SimulationDef d = baseDef(1e-5);
  d.gravity = {0, 0, -9.81};
  d.threads = threads;
  d.rolling_model = model;
  d.materials = {softMaterial(), material("steel", 2e8, 0.3, 7800)};
  d.interactions = {interaction("soft", "soft", 0.6, 0.1, 0.55), interaction("soft", "steel", 0.4, 0.05, 0.6)};
  LatticeFillDef fill;
  fill.material = "soft";
  fill.count = 640;  // above the count below which the loops run on one thread
  fill.size.kind = SizeDistributionDef::Kind::uniform;
  fill.size.min_radius = 2e-3;
  fill.size.max_radius = 3e-3;
  fill.region_min = {0.003, 0.003, 0.003};
  fill.region_max = {L - 0.003, L - 0.003, 0.12};
  fill.velocity = {0, 0, -0.5};
  fill.velocity_jitter = 0.3;
  d.fills = {fill};
  d.domain_min = {-0.01, -0.01, -0.01};
  d.domain_max = {L + 0.01, L + 0.01, 0.17};
  d.walls = {plane("floor", "steel", {0, 0, 0}, {0, 0, 1}), plane("x0", "steel", {0, 0, 0}, {1, 0, 0}),
             plane("x1", "steel", {L, 0, 0}, {-1, 0, 0}), plane("y0", "steel", {0, 0, 0}, {0, 1, 0}),
             plane("y1", "steel", {0, L, 0}, {0, -1, 0})};
  return d;
}

}  // namespace

TEST_CASE("the same state hash with 1 and 2 threads (EDEM, CDT, EPSD)", "[sim][verify][determinism][slow]") {
  const int steps = 8000;
  std::uint64_t edem_hash = 0;
  for (auto model : {RollingModelKind::edem, RollingModelKind::cdt, RollingModelKind::epsd}) {
    INFO("rolling model " << rollingModelName(model));
    Simulation one(settlingBox(model, 1));
    Simulation two(settlingBox(model, 2));
    REQUIRE(one.threads() == 1);
    REQUIRE(two.threads() == 2);
    // Enough spheres that the two-thread run takes its parallel paths.
    REQUIRE(two.particles().size() >= static_cast<size_t>(Simulation::kMinParallelParticles));
    // Three threads for one model: parts and chunks that fall unevenly on two cores.
    std::optional<Simulation> three;
    if (model == RollingModelKind::edem) three.emplace(settlingBox(model, 3));
    for (int k = 0; k < steps; ++k) {
      one.step();
      two.step();
      if (three) three->step();
    }
    if (three) {
      CHECK(three->stateHash().value() == one.stateHash().value());
      for (size_t w = 0; w < one.wallForces().size(); ++w)
        CHECK(three->wallForces()[w].force == one.wallForces()[w].force);
    }
    GT_REPORT("determinism " << rollingModelName(model) << ": hash 1 thread " << one.stateHash().hex() << ", 2 threads "
                             << two.stateHash().hex() << ", contacts " << one.contactCount() << ", builds "
                             << one.neighbors().builds);
    CHECK(one.stateHash().value() == two.stateHash().value());
    // The walls' force histories too, to the bit (summed in blocks on the threads).
    REQUIRE(one.wallForces().size() == two.wallForces().size());
    for (size_t w = 0; w < one.wallForces().size(); ++w) {
      CHECK(one.wallForces()[w].force == two.wallForces()[w].force);
      CHECK(one.wallForces()[w].torque == two.wallForces()[w].torque);
    }
    CHECK(norm(one.wallForces()[0].force.back()) > 0);  // the floor carries the bed
    // Several blocks of wall contacts (sumWallBlocks' 64), so their order is exercised too.
    CHECK(one.neighbors().wall_index.size() > 3 * 64);
    if (model == RollingModelKind::edem) {
      // One more step, recorded as sampled: the totals against a plain sum over the contacts.
      SimulationDef d = settlingBox(model, 2);
      d.wall_force_sampling = WallForceSampling::sample;
      d.wall_record_interval = d.dt;
      Simulation sampled(d);
      for (int k = 0; k < 2000; ++k) sampled.step();
      const NeighborList& nl = sampled.neighbors();
      std::vector<Vec3> sum(sampled.wallForces().size());
      for (size_t s = 0; s < nl.wall_index.size(); ++s) sum[nl.wall_index[s]] += nl.wall_force[s];
      for (size_t w = 0; w < sum.size(); ++w)
        CHECK(norm(sampled.wallForces()[w].force.back() - sum[w]) <= 1e-12 * (norm(sum[w]) + 1e-9));
      CHECK(norm(sum[0]) > 0);
    }
    // Not vacuous: the bed is in contact and has been rebuilt and reordered many times.
    CHECK(one.contactCount() > 300);
    CHECK(one.neighbors().builds > 10);
    if (model == RollingModelKind::edem) edem_hash = one.stateHash().value();
    else CHECK(one.stateHash().value() != edem_hash);  // the models differ, and the hash sees it
    // Switching the thread count mid-run changes nothing either.
    if (model == RollingModelKind::epsd) {
      Simulation mixed(settlingBox(model, 1));
      for (int k = 0; k < steps; ++k) {
        if (k == steps / 2) mixed.setThreads(2);
        mixed.step();
      }
      CHECK(mixed.stateHash().value() == one.stateHash().value());
    }
  }
}

TEST_CASE("the same state hash with 1 and 2 threads for clumps among spheres",
          "[sim][verify][determinism][slow]") {
  // 300 dimers and 150 spheres settling together: the bodies are sorted by their members and
  // split between the threads by the particles' ranges, lanes of bodies included.
  auto def = [](int threads) {
    SimulationDef d = settlingBox(RollingModelKind::edem, threads);
    d.shapes = {ClumpShapeDef{"dimer", {{{-1.2e-3, 0, 0}, 2e-3}, {{1.2e-3, 0, 0}, 2e-3}}, 1.0}};
    d.fills[0].shape = "dimer";
    d.fills[0].count = 300;
    d.fills[0].region_max.z = 0.12;
    LatticeFillDef spheres = d.fills[0];
    spheres.shape.clear();
    spheres.count = 150;
    spheres.region_min.z = 0.13;
    spheres.region_max.z = 0.17;
    d.fills.push_back(spheres);
    d.domain_max.z = 0.2;
    return d;
  };
  const int steps = 20000;
  Simulation one(def(1)), two(def(2)), mixed(def(2));
  REQUIRE(one.bodies().size() == 300);
  REQUIRE(one.particles().size() == 750);
  for (int k = 0; k < steps; ++k) {
    if (k == steps / 2) mixed.setThreads(1);
    one.step();
    two.step();
    mixed.step();
  }
  GT_REPORT("determinism clumps: hash " << one.stateHash().hex() << ", contacts "
                                        << one.contactCount() << ", builds "
                                        << one.neighbors().builds);
  CHECK(one.stateHash().value() == two.stateHash().value());
  CHECK(mixed.stateHash().value() == one.stateHash().value());
  CHECK(one.contactCount() > 300);
  CHECK(one.neighbors().builds > 10);
}
