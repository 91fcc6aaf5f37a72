#include "graintwin/sim/rigs/slump_run.h"

#include <chrono>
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
  if (final_state) *final_state = std::move(slump);
  return out;
}

}  // namespace graintwin::sim::rigs
