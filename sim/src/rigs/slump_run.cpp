#include "graintwin/sim/rigs/slump_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "graintwin/sim/simulation.h"

namespace graintwin::sim::rigs {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Runs until the definition's end time or rest; true at rest.
bool runPhase(Simulation& s, SlumpPhase phase, const SlumpObserver& o) {
  const double end = s.def().end_time;
  auto report = [&](const Simulation& sim) {
    if (o.progress) o.progress(sim, phase);
  };
  s.run(end, report, o.every);
  report(s);
  return s.time() + 0.5 * s.dt() < end;
}

ContainerRegion tubeRegion(const SlumpRigDef& rig) {
  ContainerRegion c;
  c.cylinder = true;
  c.base_center = {0, 0, 0};
  c.radius = 0.5 * rig.tube_inner_diameter;
  return c;
}

void checkFill(const SlumpRigDef& rig, SlumpOutcome& out) {
  const double off = out.fill.fill_height / rig.fill_height - 1;
  if (std::abs(off) > 0.05)
    out.warnings.push_back("fill height " + std::to_string(out.fill.fill_height * 1e3) + " mm is " +
                           std::to_string(static_cast<int>(std::lround(off * 100))) +
                           " % off the target; adjust fill.packing_fraction or the material's "
                           "fill_bulk_density_kg_m3");
  if (!out.fill_at_rest)
    out.warnings.push_back("the fill was not at rest at fill.time_limit_s; released anyway");
}

}  // namespace

void measureSlump(const Simulation& sim, const SlumpRigDef& rig, double fill_height,
                  SlumpOutcome& out) {
  const SphereSet spheres = pileSpheres(sim, 0.0);
  out.pile = measurePileOf(spheres, 0.0, rig.profile_grid, rig.window, rig.radial_sectors);
  out.column_failed = out.pile.side.pile_height < rig.failed_fraction * fill_height;
}

SlumpOutcome runSlump(const SlumpScene& scene, const SlumpRigDef& rig,
                      const std::string& checkpoint, const SlumpObserver& observer,
                      std::unique_ptr<Simulation>* final_state) {
  SlumpOutcome out;
  const auto t0 = std::chrono::steady_clock::now();
  auto fill = std::make_unique<Simulation>(scene.def);
  out.fill_at_rest = runPhase(*fill, SlumpPhase::fill, observer);
  out.fill = measureBulkDensity(*fill, tubeRegion(rig));
  out.release_time = fill->time();
  out.fill_wall_time = secondsSince(t0);
  checkFill(rig, out);
  const auto t1 = std::chrono::steady_clock::now();
  const std::string fingerprint = "slump rig " + rig.name;
  fill->saveCheckpoint(checkpoint, fingerprint);
  fill.reset();
  auto slump = std::make_unique<Simulation>(releasedDef(scene, rig, out.release_time));
  slump->loadCheckpoint(checkpoint, fingerprint);
  std::remove(checkpoint.c_str());
  out.slump_at_rest = runPhase(*slump, SlumpPhase::slump, observer);
  out.slump_wall_time = secondsSince(t1);
  out.end_time = slump->time();
  out.steps = slump->stepCount();
  out.particles = slump->particles().size();
  out.kinetic_energy = slump->kineticEnergy();
  measureSlump(*slump, rig, out.fill.fill_height, out);
  if (!out.slump_at_rest) out.warnings.push_back("the pile was not at rest at run.time_limit_s");
  if (final_state) *final_state = std::move(slump);
  return out;
}

}  // namespace graintwin::sim::rigs
