// A small, coarse swing-arm slump (a few hundred spheres): the fill pours and rests, the tube
// halves swing clear, the pile forms with a plausible positive angle that grows with mu_r.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "graintwin/sim/rigs/slump_run.h"
#include "graintwin/sim/simulation.h"

using namespace graintwin;
using namespace graintwin::sim;
using namespace graintwin::sim::rigs;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

MaterialSet coarseCoal(double mu_r) {
  MaterialSet m;
  m.particle = {"coal", 1e7, 0.35, 1430};
  m.reference_youngs_modulus = 1e7;
  m.loose_bulk_density = 800;
  m.fill_bulk_density = 800;
  m.boundary = {"perspex", 1e7, 0.37, 1190};
  m.particle_particle = {"coal", "coal", 0.6, mu_r, 0.55};
  m.particle_boundary = {"coal", "perspex", 0.43, mu_r, 0.6};
  m.size.kind = SizeDistributionDef::Kind::uniform;
  m.size.min_radius = 2.2e-3;
  m.size.max_radius = 2.8e-3;
  return m;
}

SlumpRigDef smallRig() {
  SlumpRigDef r;
  r.name = "small";
  r.tube_inner_diameter = 0.03;
  r.tube_length = 0.08;
  r.fill_height = 0.045;
  r.pour_region_height = 0.025;
  r.pour_rate = 20000;
  r.fill_time_limit = 0.6;
  r.pivot_height = 0.2;
  r.swing_speed = 600 / kDeg;
  r.swing_angle = 35 / kDeg;
  r.base_diameter = 0.09;
  r.catch_diameter = 0.2;
  r.catch_depth = 0.03;
  r.slump_min_time = 0.2;
  r.slump_time_limit = 1.6;
  r.threads = 1;
  r.snapshot_interval = 0;
  return r;
}

struct SmallSlump {
  SlumpOutcome outcome;
  SlumpScene scene;
  std::unique_ptr<Simulation> final_state;
};

SmallSlump runSmall(double mu_r) {
  SmallSlump s;
  const SlumpRigDef rig = smallRig();
  s.scene = buildSlumpScene(rig, coarseCoal(mu_r));
  s.outcome = runSlump(s.scene, rig, {}, &s.final_state);
  return s;
}

}  // namespace

TEST_CASE("a small slump forms a pile whose angle grows with mu_r", "[rigs][slump]") {
  const SmallSlump low = runSmall(0.02);
  const SmallSlump high = runSmall(0.3);
  for (const SmallSlump* s : {&low, &high}) {
    const SlumpOutcome& o = s->outcome;
    INFO("mu_r run: fill " << o.fill.density << " kg/m^3 at " << o.fill.fill_height * 1e3
                           << " mm, released at " << o.release_time << " s, angle "
                           << o.pile.side.angle_of_repose * kDeg << " deg, height "
                           << o.pile.side.pile_height * 1e3 << " mm, end " << o.end_time << " s");
    CHECK(s->scene.fill_count > 150);
    CHECK(s->scene.fill_count < 600);
    // The fill poured, came to rest and was measured as observables.md defines it.
    CHECK(o.fill_at_rest);
    CHECK(o.fill.density > 600);
    CHECK(o.fill.density < 1000);
    CHECK(std::abs(o.fill.fill_height - 0.045) < 0.012);
    // The halves swung clear: their lower edges are well outside the base.
    for (const auto& mesh : s->final_state->meshes())
      if (mesh.def.name.rfind("tube_", 0) == 0) CHECK(std::abs(mesh.toWorld({0, 0, 0}).x) > 0.05);
    // A pile: lower than the column, with positive flank angles within the plausible range.
    CHECK(o.slump_at_rest);
    CHECK(o.column_failed);
    CHECK(o.pile.side.pile_height < o.fill.fill_height);
    CHECK(o.pile.side.pile_height > 0.005);
    CHECK(o.pile.side.left.valid);
    CHECK(o.pile.side.right.valid);
    CHECK(o.pile.side.angle_of_repose * kDeg > 5);
    CHECK(o.pile.side.angle_of_repose * kDeg < 60);
  }
  // Rolling resistance steepens and heightens the pile (seed trend 1).
  CHECK(high.outcome.pile.side.angle_of_repose > low.outcome.pile.side.angle_of_repose + 3 / kDeg);
  CHECK(high.outcome.pile.side.pile_height > low.outcome.pile.side.pile_height);
}

TEST_CASE("the lifted-cylinder variant raises the whole tube and leaves a pile", "[rigs][slump]") {
  SlumpRigDef rig = smallRig();
  rig.release = ReleaseKind::lift;
  rig.lift_speed = 0.2;
  rig.lift_distance = 0.1;
  const SlumpScene scene = buildSlumpScene(rig, coarseCoal(0.1));
  std::unique_ptr<Simulation> final_state;
  const SlumpOutcome o = runSlump(scene, rig, {}, &final_state);
  for (const auto& mesh : final_state->meshes())
    if (mesh.def.name.rfind("tube_", 0) == 0) {
      CHECK(mesh.toWorld({0, 0, 0}).z == Approx(0.1).margin(1e-6));
      CHECK(std::abs(mesh.toWorld({0, 0, 0}).x) < 1e-9);
    }
  CHECK(o.column_failed);
  CHECK(o.pile.side.left.valid);
  CHECK(o.pile.side.right.valid);
  CHECK(o.pile.side.angle_of_repose * kDeg > 5);
  CHECK(o.pile.side.angle_of_repose * kDeg < 60);
}
