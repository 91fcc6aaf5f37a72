// Drop test and CoR search (drop_test.h, cor_search.h): a sphere rebounds with the input CoR
// (Hertz with the EDEM damping reproduces e exactly in the continuum: tests/sim/test_restitution),
// so the search recovers the input CoR of a sphere; a flat pair rebounds with the input CoR (each
// member carries half the mass and both hit at once), a tilted pair below it, so the search finds
// an input CoR above the target; the root finder on an analytic function.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "graintwin/sim/rigs/cor_search.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "sim_test_util.h"

using namespace graintwin;
using namespace graintwin::sim;
using namespace graintwin::sim::rigs;

namespace {

const std::string kRoot = GRAINTWIN_SOURCE_DIR;
const std::string kDrop = kRoot + "/datasets/rigs/drop-test.toml";
const std::string kDry = kRoot + "/datasets/materials/washed-coal-dry.toml";

RigInputs<DropRigDef> dropInputs(const std::vector<std::string>& overrides = {}) {
  return loadRigInputs(kDrop, kDry, overrides, readDropRig);
}

}  // namespace

TEST_CASE("the bracketing root finder solves a monotone function", "[rigs][drop]") {
  const RootResult r =
      bracketRoot([](double x) { return std::tanh(3 * x) - 0.3; }, -1, 2, 1e-9, 1e-12, 60);
  CHECK(r.bracketed);
  CHECK(r.converged);
  CHECK(r.x == Approx(std::atanh(0.3) / 3).epsilon(1e-7));
  CHECK(r.evaluations.size() < 20);
  const RootResult none = bracketRoot([](double x) { return x + 5; }, 0, 1, 1e-6, 1e-9, 10);
  CHECK_FALSE(none.bracketed);
}

TEST_CASE("drop test: a sphere rebounds with the input CoR", "[rigs][drop]") {
  RigInputs<DropRigDef> in = dropInputs({"particle.shape=sphere"});
  const DropRigDef rig = in.rig;
  for (double e : {0.3, 0.55, 0.8}) {
    const DropSeries d = runDrops(rig, in.material, e);
    INFO("input " << e << ": measured " << d.restitution);
    CHECK(d.restitution == Approx(e).epsilon(0.01));
    CHECK(d.drops[0].vertical_restitution == Approx(d.restitution).epsilon(1e-6));
    CHECK(d.drops[0].impact_speed == Approx(std::sqrt(2 * 9.81 * rig.height)).epsilon(0.01));
    CHECK(d.drops[0].contact_spells == 1);
    CHECK(d.drops[0].complete);
  }
}

TEST_CASE("CoR search recovers the input CoR of a sphere within 1 %", "[rigs][drop][search]") {
  RigInputs<DropRigDef> in = dropInputs({"particle.shape=sphere"});
  const DropRigDef rig = in.rig;
  // The target measured on the same rig at input 0.7, and the lab's 0.55 (a sphere: input = it).
  const double measured = runDrops(rig, in.material, 0.7).restitution;
  const CorSearchResult a = searchInputRestitution(rig, in.material, measured);
  CHECK(a.converged);
  CHECK(a.input_restitution == Approx(0.7).epsilon(0.01));
  const CorSearchResult b = searchInputRestitution(rig, in.material, 0.55);
  GT_REPORT("drop sphere: target " << measured << " (input 0.7) -> " << a.input_restitution
                                   << "; target 0.55 -> " << b.input_restitution << " in "
                                   << b.evaluations.size() << " evaluations");
  CHECK(b.converged);
  CHECK(b.input_restitution == Approx(0.55).epsilon(0.01));
  CHECK(std::abs(b.measured - 0.55) <= rig.search_tolerance);
}

TEST_CASE("CoR search: a tilted clump needs an input CoR above the target",
          "[rigs][drop][search]") {
  RigInputs<DropRigDef> in = dropInputs({"particle.shape=pair", "drop.measure=vertical"});
  DropRigDef rig = in.rig;
  // Lying flat, both members hit together: the input CoR comes back.
  rig.orientations = {Quaternion{}};
  CHECK(runDrops(rig, in.material, 0.55).restitution == Approx(0.55).epsilon(0.02));
  // Tilted 20 and 30 deg about y: one member hits first and the clump spins off, its centre of
  // mass rebounding slower than the input CoR says.
  const double deg = std::numbers::pi / 180;
  rig.orientations = {Quaternion::fromAxisAngle({0, 1, 0}, 20 * deg),
                      Quaternion::fromAxisAngle({0, 1, 0}, 30 * deg)};
  const DropSeries tilted = runDrops(rig, in.material, 0.55);
  CHECK(tilted.restitution < 0.5);
  CHECK(tilted.drops[0].rebound_spin > 10);
  const CorSearchResult s = searchInputRestitution(rig, in.material, 0.55);
  GT_REPORT("drop pair tilted 20/30 deg, vertical measure: measured "
            << tilted.restitution << " at input 0.55; target 0.55 -> input "
            << s.input_restitution);
  CHECK(s.converged);
  CHECK(s.input_restitution > 0.6);
  CHECK(std::abs(s.measured - 0.55) <= rig.search_tolerance);
}

TEST_CASE("CoR search: the speed measure of a tilted clump, as the engine gives it",
          "[rigs][drop][search]") {
  // |v'| / |v| of a pair standing on one member exceeds the input CoR: the engine's contact law
  // gives each member half the clump's mass (clump_dynamics.cpp), so a single-member impact of the
  // whole mass is under-damped (an upright pair: 0.66 at input 0.55). The search still finds the
  // input that reproduces the target, here below it.
  RigInputs<DropRigDef> in = dropInputs({"particle.shape=pair"});
  DropRigDef rig = in.rig;
  rig.orientations = {Quaternion::fromAxisAngle({0, 1, 0}, std::numbers::pi / 2)};
  const DropSeries upright = runDrops(rig, in.material, 0.55);
  CHECK(upright.restitution > 0.6);
  CHECK(upright.drops[0].rebound_spin < 1e-6);
  const CorSearchResult s = searchInputRestitution(rig, in.material, 0.55);
  GT_REPORT("drop pair upright, speed measure: measured " << upright.restitution
                                                          << " at input 0.55; target 0.55 -> input "
                                                          << s.input_restitution);
  CHECK(s.converged);
  CHECK(s.input_restitution < 0.5);
  CHECK(std::abs(s.measured - 0.55) <= rig.search_tolerance);
}
