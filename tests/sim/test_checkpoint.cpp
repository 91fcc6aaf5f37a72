// Checkpoint and restart: a run stopped mid-way and resumed ends bit-identical.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "graintwin/core/state_hash.h"
#include "graintwin/sim/simulation.h"

using namespace graintwin;
using namespace graintwin::sim;

namespace {

// Spheres settling in a box with a tilting wall, while clumps are poured in at a rate: every
// kind of evolving state (contact history, EPSD springs, bodies, pour RNG, wall motion).
SimulationDef busyScene(RollingModelKind rolling) {
  SimulationDef d;
  d.dt = 1e-5;
  d.end_time = 1;
  d.seed = 11;
  d.rolling_model = rolling;
  d.domain_min = {-0.05, -0.05, -0.05};
  d.domain_max = {0.1, 0.1, 0.2};
  d.materials = {{"grain", 1e7, 0.35, 1430}, {"steel", 2e11, 0.3, 7800}};
  d.interactions = {{"grain", "grain", 0.6, 0.1, 0.55}, {"grain", "steel", 0.5, 0.1, 0.6}};
  d.shapes = {{"dimer", {{{-1.5e-3, 0, 0}, 2e-3}, {{1.5e-3, 0, 0}, 2e-3}}, 1.0}};
  LatticeFillDef fill;
  fill.material = "grain";
  fill.count = 300;
  fill.size.kind = SizeDistributionDef::Kind::uniform;
  fill.size.min_radius = 2e-3;
  fill.size.max_radius = 2.5e-3;
  fill.region_min = {0, 0, 0};
  fill.region_max = {0.05, 0.05, 0.08};
  fill.velocity_jitter = 0.1;
  d.fills = {fill};
  PourDef pour;
  pour.material = "grain";
  pour.shape = "dimer";
  pour.count = 40;
  pour.size.radius = 2.2e-3;
  pour.region_min = {0.005, 0.005, 0.1};
  pour.region_max = {0.045, 0.045, 0.13};
  pour.rate = 4000;
  pour.interval = 0.002;
  pour.velocity = {0, 0, -0.3};
  d.pours = {pour};
  auto plane = [&](const char* name, Vec3 p, Vec3 n) {
    WallDef w;
    w.name = name;
    w.material = "steel";
    w.point = p;
    w.normal = n;
    d.walls.push_back(w);
  };
  plane("floor", {0, 0, 0}, {0, 0, 1});
  plane("x0", {0, 0, 0}, {1, 0, 0});
  plane("y0", {0, 0, 0}, {0, 1, 0});
  plane("y1", {0, 0.05, 0}, {0, -1, 0});
  plane("x1", {0.05, 0, 0}, {-1, 0, 0});
  // The x1 wall swings outwards about its bottom edge.
  d.walls.back().motion.push_back({0.005, 0.05, {}, {0, 0.5, 0}, {0.05, 0, 0}});
  return d;
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Writes `body` (a checkpoint without its trailing checksum) with a checksum that matches it, so
// that the loader gets past the checksum and meets what is wrong inside.
void writeWithChecksum(const std::string& path, const std::string& body) {
  StateHash h;
  h.addBytes(body.data(), body.size());
  const std::uint64_t sum = h.value();
  std::ofstream out(path, std::ios::binary);
  out << body;
  out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
}

}  // namespace

TEST_CASE("a resumed run ends bit-identical to an uninterrupted one", "[sim][checkpoint]") {
  for (RollingModelKind rolling : {RollingModelKind::edem, RollingModelKind::epsd}) {
    const SimulationDef def = busyScene(rolling);
    const std::int64_t total = 3000, stop = 1700;
    Simulation straight(def);
    for (std::int64_t k = 0; k < total; ++k) straight.step();

    const std::string path = "checkpoint-test.bin";
    {
      Simulation first(def);
      for (std::int64_t k = 0; k < stop; ++k) first.step();
      first.saveCheckpoint(path, "config v1");
    }  // the first run is gone, as after a kill
    Simulation resumed(def);
    resumed.loadCheckpoint(path, "config v1");
    CHECK(resumed.stepCount() == stop);
    for (std::int64_t k = stop; k < total; ++k) resumed.step();

    CHECK(resumed.particles().size() == straight.particles().size());
    CHECK(resumed.bodies().size() == straight.bodies().size());
    CHECK(resumed.bodies().size() > 0);
    CHECK(resumed.stateHash().value() == straight.stateHash().value());
    CHECK(resumed.wallForces()[0].force.size() == straight.wallForces()[0].force.size());
    CHECK(resumed.wallForces()[0].force.back().z == straight.wallForces()[0].force.back().z);
    std::filesystem::remove(path);
  }
}

TEST_CASE("a damaged or foreign checkpoint is refused with a clear error", "[sim][checkpoint]") {
  const SimulationDef def = busyScene(RollingModelKind::edem);
  Simulation s(def);
  for (int k = 0; k < 50; ++k) s.step();
  const std::string path = "checkpoint-bad.bin";
  s.saveCheckpoint(path, "config v1");
  Simulation t(def);
  CHECK_THROWS_WITH(t.loadCheckpoint(path, "config v2"), Catch::Contains("another configuration"));
  // Truncate it: the checksum no longer matches.
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size / 2);
  CHECK_THROWS_WITH(t.loadCheckpoint(path, "config v1"), Catch::Contains("corrupt checkpoint"));
  std::ofstream(path) << "hello";
  CHECK_THROWS_WITH(t.loadCheckpoint(path, "config v1"), Catch::Contains("not a graintwin checkpoint"));
  std::filesystem::remove(path);
  CHECK_THROWS_WITH(t.loadCheckpoint(path, "config v1"), Catch::Contains("cannot read"));
}

TEST_CASE("a checkpoint that reads wrong inside leaves the simulation as it was",
          "[sim][checkpoint]") {
  const SimulationDef def = busyScene(RollingModelKind::edem);
  Simulation s(def);
  for (int k = 0; k < 300; ++k) s.step();
  const std::string path = "checkpoint-inside.bin";
  s.saveCheckpoint(path, "config v1");
  const std::string good = readBytes(path);
  const std::string body = good.substr(0, good.size() - sizeof(std::uint64_t));

  Simulation t(def);
  for (int k = 0; k < 20; ++k) t.step();
  const std::uint64_t before = t.stateHash().value();
  // Bytes cut out of the middle of the state, the checksum made to match: the reading runs out
  // of data part-way through the arrays.
  writeWithChecksum(path, body.substr(0, body.size() / 2) + body.substr(body.size() / 2 + 4000));
  CHECK_THROWS_WITH(t.loadCheckpoint(path, "config v1"), Catch::Contains("corrupt checkpoint"));
  CHECK(t.stateHash().value() == before);
  CHECK(t.stepCount() == 20);
  // Bytes after the state: read whole, but it is not the state this build writes.
  writeWithChecksum(path, body + std::string(16, '\0'));
  CHECK_THROWS_WITH(t.loadCheckpoint(path, "config v1"), Catch::Contains("unread bytes"));
  CHECK(t.stateHash().value() == before);
  // The intact file still loads, and the simulation takes its state.
  writeWithChecksum(path, body);
  t.loadCheckpoint(path, "config v1");
  CHECK(t.stateHash().value() == s.stateHash().value());
  CHECK(t.stepCount() == 300);
  t.step();  // and steps on
  std::filesystem::remove(path);
}

TEST_CASE("a wall motion set during the run is part of the resumed state", "[sim][checkpoint]") {
  const SimulationDef def = busyScene(RollingModelKind::edem);
  Simulation straight(def), first(def);
  for (int k = 0; k < 400; ++k) {
    straight.step();
    first.step();
  }
  // The floor starts rising at t = 5 ms, decided during the run.
  const std::vector<MotionSegmentDef> lift{{0.005, 1, {0, 0, 0.05}, {}, {}}};
  straight.setWallMotion(0, lift);
  first.setWallMotion(0, lift);
  CHECK_THROWS_WITH(first.setWallMotion(0, {{0.001, 1, {}, {}, {}}}), Catch::Contains("in the past"));
  for (int k = 0; k < 800; ++k) {
    straight.step();
    first.step();
  }
  first.saveCheckpoint("checkpoint-motion.bin", "v");
  Simulation resumed(def);
  resumed.loadCheckpoint("checkpoint-motion.bin", "v");
  for (int k = 0; k < 400; ++k) {
    straight.step();
    resumed.step();
  }
  CHECK(straight.walls()[0].def.point.z > 0.0002);  // the floor did rise
  CHECK(resumed.stateHash().value() == straight.stateHash().value());
  std::filesystem::remove("checkpoint-motion.bin");
}
