#include "graintwin/sim/rigs/slump_run.h"

#include <cmath>
#include <memory>

#include "graintwin/sim/rigs/rig_scene_parts.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim::rigs {

namespace {

void report(const Simulation& s, SlumpPhase phase, const SlumpObserver& o) {
  if (o.progress) o.progress(s, phase);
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

struct SlumpClocks {
  PhaseWallClock fill, slump;
};

// The fill, then its bulk density in the tube.
RunPhase fillPhase(const SlumpRigDef& rig, SlumpOutcome& out, SlumpClocks& clocks) {
  return rigFillPhase([&rig, &out, &clocks](Simulation& s, bool at_rest) {
    out.fill_at_rest = at_rest;
    out.fill = measureBulkDensity(s, tubeRegion(rig));
    clocks.fill.stop();
    out.fill_wall_time = clocks.fill.seconds();
  });
}

// From the release (the tube's motion set now) to the slump time limit, or rest (kinetic energy
// below the released definition's rest_kinetic_energy, checked every 100 steps after its
// rest_min_time).
RunPhase slumpPhase(const SlumpScene& scene, const SlumpRigDef& rig, SlumpOutcome& out,
                    SlumpClocks& clocks) {
  RunPhase p;
  p.name = "slump";
  p.begin = [&scene, &rig, &out, &clocks](Simulation& s) {
    clocks.slump.start();
    out.release_time = s.time();
    out.definition = releasedDef(scene, rig, out.release_time);
    for (int k = 0; k < 2; ++k) {
      const size_t mesh = static_cast<size_t>(scene.tube_mesh_first + k);
      s.setMeshMotion(mesh, out.definition.meshes[mesh].motion);
    }
  };
  p.end_time = [&out](const Simulation&) { return out.definition.end_time; };
  p.done = [&out](Simulation& s) {
    out.slump_at_rest = s.stepCount() % 100 == 0 && s.time() >= out.definition.rest_min_time &&
                        s.kineticEnergy() < out.definition.rest_kinetic_energy;
    return out.slump_at_rest;
  };
  p.finish = [&out, &clocks](Simulation&) {
    clocks.slump.stop();
    out.slump_wall_time = clocks.slump.seconds();
  };
  return p;
}

// What the phases keep: the fill's measurement, the release time (the released definition is
// derived from it) and the wall clocks.
PhaseState slumpState(const SlumpScene& scene, const SlumpRigDef& rig, SlumpOutcome& out,
                      SlumpClocks& clocks) {
  PhaseState st;
  st.save = [&out, &clocks](StateBytesWriter& w) {
    w.pod<std::uint8_t>(out.fill_at_rest);
    w.pod(out.fill);
    w.pod(out.release_time);
    w.pod<std::uint8_t>(!out.definition.meshes.empty());
    clocks.fill.save(w);
    clocks.slump.save(w);
  };
  st.load = [&scene, &rig, &out, &clocks](StateBytesReader& r) {
    std::uint8_t at_rest = 0, released = 0;
    r.pod(at_rest);
    r.pod(out.fill);
    r.pod(out.release_time);
    r.pod(released);
    clocks.fill.load(r);
    clocks.slump.load(r);
    out.fill_at_rest = at_rest != 0;
    out.fill_wall_time = clocks.fill.seconds();
    if (released) out.definition = releasedDef(scene, rig, out.release_time);
  };
  return st;
}

}  // namespace

void measureSlump(const Simulation& sim, const SlumpRigDef& rig, double fill_height,
                  SlumpOutcome& out) {
  const SphereSet spheres = pileSpheres(sim, 0.0);
  out.pile = measurePileOf(spheres, 0.0, rig.profile_grid, rig.window, rig.radial_sectors);
  out.column_failed = out.pile.side.pile_height < rig.failed_fraction * fill_height;
}

SlumpOutcome runSlump(const SlumpScene& scene, const SlumpRigDef& rig,
                      const SlumpObserver& observer, std::unique_ptr<Simulation>* final_state,
                      const RunControl& control) {
  SlumpOutcome out;
  SlumpClocks clocks;
  clocks.fill.start();
  auto s = std::make_unique<Simulation>(scene.def);
  RunDriver driver({fillPhase(rig, out, clocks), slumpPhase(scene, rig, out, clocks)},
                   slumpState(scene, rig, out, clocks));
  const RunControl c =
      withRigProgress(control, observer.every, [&](const Simulation& sim, const PhaseProgress& p) {
        report(sim, p.index == 0 ? SlumpPhase::fill : SlumpPhase::slump, observer);
      });
  const DriverStop stop = driver.run(*s, c);
  out.phase = driver.phaseName();
  out.end_time = s->time();
  out.steps = s->stepCount();
  out.particles = s->particles().size();
  out.kinetic_energy = s->kineticEnergy();
  if (stop == DriverStop::interrupted) {
    out.interrupted = true;
  } else {
    checkFill(rig, out);
    measureSlump(*s, rig, out.fill.fill_height, out);
    if (!out.slump_at_rest) out.warnings.push_back("the pile was not at rest at run.time_limit_s");
  }
  if (final_state) *final_state = std::move(s);
  return out;
}

}  // namespace graintwin::sim::rigs
