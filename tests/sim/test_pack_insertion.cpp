// Insertion "pack": the requested count placed at random without overlaps wholly inside a tube
// at a solid fraction of 0.3 (where LIGGGHTS's insert/pack stops), with no attempt count; a
// request beyond what fits is refused saying how many fit.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <numbers>

#include "graintwin/core/error.h"
#include "graintwin/sim/config_file.h"
#include "sim_test_util.h"

using namespace gt_test;

namespace {

constexpr double kTubeRadius = 0.03, kHeight = 0.1;

// A 60 mm tube with a floor, and a pack pour filling its lower 100 mm.
SimulationDef packedTube(double solid_fraction, SizeDistributionDef size, std::uint64_t seed) {
  SimulationDef d = baseDef(1e-5);
  d.gravity = {0, 0, -9.81};
  d.seed = seed;
  d.domain_min = {-0.05, -0.05, -0.01};
  d.domain_max = {0.05, 0.05, 0.2};
  d.materials = {softMaterial(), material("perspex", 3e9, 0.35, 1190)};
  d.interactions = {interaction("soft", "soft", 0.5, 0.05, 0.5),
                    interaction("soft", "perspex", 0.4, 0.05, 0.5)};
  PourDef pour;
  pour.material = "soft";
  pour.method = PourMethod::pack;
  pour.solid_fraction = solid_fraction;
  pour.size = size;
  pour.region = PourRegion::cylinder;
  pour.center = {0, 0, 0};
  pour.radius = kTubeRadius;
  pour.height = kHeight;
  d.pours = {pour};
  WallDef tube;
  tube.name = "tube";
  tube.material = "perspex";
  tube.type = WallType::cylinder;
  tube.normal = {0, 0, 1};
  tube.radius = kTubeRadius;
  tube.length = 0.15;
  d.walls = {plane("floor", "perspex", {0, 0, 0}, {0, 0, 1}), tube};
  return d;
}

SizeDistributionDef oneSize(double r) {
  SizeDistributionDef s;
  s.radius = r;
  return s;
}

// Largest overlap between any two spheres [m] (<= 0: none), on a cell grid.
double largestOverlap(const ParticleArrays& p) {
  double worst = -1;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) {
      const double reach = p.radius[i] + p.radius[j];
      const Vec3 d = p.position[i] - p.position[j];
      if (std::abs(d.x) < reach && std::abs(d.y) < reach && std::abs(d.z) < reach)
        worst = std::max(worst, reach - norm(d));
    }
  return worst;
}

double solidFraction(const ParticleArrays& p) {
  double v = 0;
  for (double r : p.radius) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v / (std::numbers::pi * kTubeRadius * kTubeRadius * kHeight);
}

}  // namespace

TEST_CASE("pack insertion places the requested count in a tube at solid fraction 0.3",
          "[sim][pour][pack]") {
  SizeDistributionDef spread;
  spread.kind = SizeDistributionDef::Kind::uniform;
  spread.min_radius = 1.5e-3;
  spread.max_radius = 2.5e-3;
  for (const auto& [name, size] :
       {std::pair{"one size, 2 mm", oneSize(2e-3)}, std::pair{"1.5-2.5 mm", spread}})
    for (std::uint64_t seed : {1, 2, 3}) {
      INFO(name << ", seed " << seed);
      const SimulationDef def = packedTube(0.3, size, seed);
      const auto start = std::chrono::steady_clock::now();
      Simulation s(def);
      s.step();  // the pour is due at t = 0
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const PourOutcome outcome = pourOutcome(s.def().pours[0], s.pourStates()[0]);
      const ParticleArrays& p = s.particles();
      GT_REPORT("pack " << name << " seed " << seed << ": " << p.size()
                        << " spheres, solid fraction " << solidFraction(p) << ", " << seconds
                        << " s");
      CHECK(outcome.complete());
      CHECK(p.size() == outcome.requested);
      CHECK(p.size() > 1000);
      // The requested solid fraction, to the volume of one sphere (the count is rounded).
      const double one = 4.0 / 3.0 * std::numbers::pi * std::pow(maxRadius(size), 3) /
                         (std::numbers::pi * kTubeRadius * kTubeRadius * kHeight);
      CHECK(
          solidFraction(p) ==
          Approx(0.3).margin(one + (size.kind == SizeDistributionDef::Kind::constant ? 0 : 0.01)));
      // Wholly inside the tube's lower 100 mm, and no overlaps (one step of motion at most:
      // they were placed apart, then fell for one step).
      for (size_t i = 0; i < p.size(); ++i) {
        CHECK(std::hypot(p.position[i].x, p.position[i].y) + p.radius[i] <= kTubeRadius + 1e-9);
        CHECK(p.position[i].z - p.radius[i] >= -1e-9);
        CHECK(p.position[i].z + p.radius[i] <= kHeight + 1e-9);
      }
      CHECK(largestOverlap(p) <= 0);
      CHECK(seconds < 30);
    }
}

TEST_CASE("pack insertion asked for more than fits says how many fit", "[sim][pour][pack]") {
  Simulation s(packedTube(0.5, oneSize(2e-3), 1));
  try {
    s.step();
    FAIL("a solid fraction of 0.5 cannot be reached by random placement");
  } catch (const InputError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("pour[0].solid_fraction") != std::string::npos);
    CHECK(what.find("holds only") != std::string::npos);
    // What it reached: random sequential placement saturates near 0.38 of the centres' room
    // (~0.33 of the tube here, with the wall's layer).
    const size_t placed = pourOutcome(s.def().pours[0], s.pourStates()[0]).placed;
    const double fraction = solidFraction(s.particles());
    CHECK(s.particles().size() == placed);
    CHECK(fraction > 0.3);
    CHECK(fraction < 0.42);
  }
}

TEST_CASE("pack insertion refuses an attempt count and a rate", "[sim][pour][pack]") {
  SimulationDef d = packedTube(0.3, oneSize(2e-3), 1);
  d.pours[0].rate = 100;
  CHECK_THROWS_WITH(validate(d), Catch::Contains("pour[0].rate_per_s"));
  d = packedTube(0.3, oneSize(2e-3), 1);
  d.pours[0].method = PourMethod::attempts;
  CHECK_THROWS_WITH(validate(d), Catch::Contains("pour[0].solid_fraction"));
}

TEST_CASE("the bundled slump-release example packs its tube and removes it at 0.3 s",
          "[sim][pour][pack][example]") {
  const auto config = loadSimulationConfig(std::string(GRAINTWIN_SOURCE_DIR) +
                                           "/datasets/examples/slump-release.toml");
  CHECK(config.def.leaving_domain == LeavingDomain::remove);
  REQUIRE(config.def.walls.size() == 2);
  CHECK(removalStep(config.def.walls[1].remove_at, config.def.dt) == 30000);
  Simulation s(config.def);
  s.step();
  CHECK(s.particles().size() == 2531);  // 0.3 of the tube's lower 100 mm in 2 mm spheres
  CHECK(pourOutcome(s.def().pours[0], s.pourStates()[0]).complete());
}
