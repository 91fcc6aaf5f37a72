#include "graintwin/sim/rigs/slump_run.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "graintwin/sim/rigs/rig_scene_parts.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim::rigs {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void report(const Simulation& s, SlumpPhase phase, const SlumpObserver& o) {
  if (o.progress) o.progress(s, phase);
}

// After release: to `released.end_time`, or rest (kinetic energy below
// released.rest_kinetic_energy, checked every 100 steps after released.rest_min_time).
bool runSlumpPhase(Simulation& s, const SimulationDef& released, const SlumpObserver& o) {
  const std::int64_t every = std::max<std::int64_t>(1, o.every);
  while (s.time() + 0.5 * s.dt() < released.end_time) {
    s.step();
    if (s.stepCount() % every == 0) report(s, SlumpPhase::slump, o);
    if (s.stepCount() % 100 == 0 && s.time() >= released.rest_min_time &&
        s.kineticEnergy() < released.rest_kinetic_energy) {
      report(s, SlumpPhase::slump, o);
      return true;
    }
  }
  report(s, SlumpPhase::slump, o);
  return false;
}

ContainerRegion tubeRegion(const SlumpRigDef& rig) {
  ContainerRegion c;
  c.cylinder = true;
  c.base_center = {0, 0, 0};
  c.radius = 0.5 * rig.tube_inner_diameter;
  return c;
}

void checkFill(const SlumpRigDef& rig, SlumpOutcome& out) {
  if (const std::string w = fillHeightWarning(out.fill.fill_height, rig.fill_height); !w.empty())
    out.warnings.push_back(w);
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
                      const SlumpObserver& observer, std::unique_ptr<Simulation>* final_state) {
  SlumpOutcome out;
  const auto t0 = std::chrono::steady_clock::now();
  auto s = std::make_unique<Simulation>(scene.def);
  out.fill_at_rest = runFillPhase(
      *s, [&](const Simulation& sim) { report(sim, SlumpPhase::fill, observer); }, observer.every);
  out.fill = measureBulkDensity(*s, tubeRegion(rig));
  out.release_time = s->time();
  out.fill_wall_time = secondsSince(t0);
  checkFill(rig, out);
  const auto t1 = std::chrono::steady_clock::now();
  out.definition = releasedDef(scene, rig, out.release_time);
  for (int k = 0; k < 2; ++k) {
    const size_t mesh = static_cast<size_t>(scene.tube_mesh_first + k);
    s->setMeshMotion(mesh, out.definition.meshes[mesh].motion);
  }
  out.slump_at_rest = runSlumpPhase(*s, out.definition, observer);
  out.slump_wall_time = secondsSince(t1);
  out.end_time = s->time();
  out.steps = s->stepCount();
  out.particles = s->particles().size();
  out.kinetic_energy = s->kineticEnergy();
  measureSlump(*s, rig, out.fill.fill_height, out);
  if (!out.slump_at_rest) out.warnings.push_back("the pile was not at rest at run.time_limit_s");
  if (final_state) *final_state = std::move(s);
  return out;
}

}  // namespace graintwin::sim::rigs
