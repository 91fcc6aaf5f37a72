#include "graintwin/sim/rigs/hopper_run.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "graintwin/core/error.h"
#include "graintwin/sim/rigs/rig_scene_parts.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim::rigs {

namespace {

constexpr double kFlightSpeed = 0.2;  // m/s, a grain between hopper and platform moving up or
                                      // down faster than this is in flight (falling, bouncing)

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void report(const Simulation& s, HopperPhase phase, const HopperObserver& o) {
  if (o.progress) o.progress(s, phase);
}

// Calls f(centre, velocity, mass) once per grain: each free sphere, each clump body.
template <class F>
void forEachGrain(const Simulation& sim, F&& f) {
  const ParticleArrays& p = sim.particles();
  for (size_t i = 0; i < p.size(); ++i)
    if (p.body[i] < 0 && p.inv_mass[i] > 0) f(p.position[i], p.velocity[i], p.mass[i]);
  const ClumpBodies& b = sim.bodies();
  for (size_t k = 0; k < b.size(); ++k) f(b.position[k], b.velocity[k], b.mass[k]);
}

// Moving spheres (clump members included) whose centres lie in (z_lo, z_hi] [m].
SphereSet spheresBetween(const Simulation& sim, double z_lo, double z_hi) {
  const ParticleArrays& p = sim.particles();
  SphereSet s;
  for (size_t i = 0; i < p.size(); ++i) {
    const double z = p.position[i].z;
    if (p.inv_mass[i] == 0 || z <= z_lo || z > z_hi) continue;
    s.centre.push_back(p.position[i]);
    s.radius.push_back(p.radius[i]);
  }
  return s;
}

// After the gate opens: to released.end_time, or the end of the discharge (checked every 100
// steps): no grain has left the hopper for flow_stop_time since the gate fully opened, and the
// kinetic energy is below released.rest_kinetic_energy. Sets out.last_exit_time; true: ended.
bool runDischarge(Simulation& s, const HopperScene& scene, const HopperRigDef& rig,
                  const SimulationDef& released, const HopperObserver& o, HopperOutcome& out) {
  const std::int64_t every = std::max<std::int64_t>(1, o.every);
  const double open_at = out.gate_time + out.gate.fully_open;
  size_t below = grainsBelowHopper(s, scene);
  double last_change = out.gate_time;
  bool ended = false;
  while (!ended && s.time() + 0.5 * s.dt() < released.end_time) {
    s.step();
    if (s.stepCount() % every == 0) report(s, HopperPhase::discharge, o);
    if (s.stepCount() % 100 != 0) continue;
    const size_t now = grainsBelowHopper(s, scene);
    if (now != below) {
      below = now;
      last_change = s.time();
    }
    const double quiet_since = std::max(last_change, open_at);
    ended = s.time() - quiet_since >= rig.flow_stop_time &&
            s.kineticEnergy() < released.rest_kinetic_energy;
  }
  out.last_exit_time = last_change - out.gate_time;
  report(s, HopperPhase::discharge, o);
  return ended;
}

ContainerRegion hopperRegion(const HopperScene& scene, const HopperRigDef& rig) {
  ContainerRegion c;
  c.cylinder = rig.shape == HopperShape::cylindrical;
  c.base_center = {0, 0, scene.base_z};
  c.radius = rig.innerHalfWidth();
  c.box_min = {-0.5 * rig.width, -0.5 * rig.depth, scene.base_z};
  c.box_max = {0.5 * rig.width, 0.5 * rig.depth, scene.base_z + rig.wall_height};
  return c;
}

SimulationDef openedDef(const HopperScene& scene, const HopperRigDef& rig, double gate_time) {
  SimulationDef def = scene.def;
  def.walls[scene.gate_wall].motion = gateMotion(scene, rig, gate_time);
  def.end_time = gate_time + rig.discharge_time_limit;
  def.rest_min_time = gate_time;
  return def;
}

void checkOutcome(const HopperRigDef& rig, HopperOutcome& out) {
  if (const std::string w = fillHeightWarning(out.fill.fill_height, rig.fill_height); !w.empty())
    out.warnings.push_back(w);
  if (!out.fill_at_rest)
    out.warnings.push_back("the fill was not at rest at fill.time_limit_s; the gate opened anyway");
  if (!out.discharge_ended)
    out.warnings.push_back(
        "the discharge had not ended (flow stopped and at rest) at "
        "run.time_limit_s");
  if (out.mass.in_flight > 0)
    out.warnings.push_back(std::to_string(out.mass.in_flight) +
                           " grains were still in flight at the end");
}

// The surface left in the hopper above the base. Cylindrical: h(r) about the axis, mirrored to
// -r. Rectangular: h(x) of the side view of a slab |y| < one particle diameter through the axis
// (the section a camera sees at a wall of a plane-flow hopper, without the walls' friction).
PileProfile hopperSurface(const Simulation& sim, const HopperScene& scene,
                          const HopperRigDef& rig) {
  const SphereSet left =
      spheresBetween(sim, scene.base_z - scene.reach, std::numeric_limits<double>::infinity());
  if (rig.shape == HopperShape::rectangular) {
    SphereSet slab;
    for (size_t i = 0; i < left.centre.size(); ++i)
      if (std::abs(left.centre[i].y) < 2 * scene.reach) {
        slab.centre.push_back(left.centre[i]);
        slab.radius.push_back(left.radius[i]);
      }
    return sideViewProfile(slab, scene.base_z, rig.profile_grid, true);
  }
  const PileProfile radial =
      radialProfile(left, 0, 0, scene.base_z, rig.profile_grid, rig.radial_sectors);
  PileProfile out;
  for (size_t k = radial.size(); k-- > 0;) {
    out.x.push_back(-radial.x[k]);
    out.h.push_back(radial.h[k]);
  }
  for (size_t k = 0; k < radial.size(); ++k) {
    out.x.push_back(radial.x[k]);
    out.h.push_back(radial.h[k]);
  }
  return out;
}

signals::DischargeSettings dischargeSettings(const Simulation& sim, const HopperRigDef& rig) {
  signals::DischargeSettings d;
  d.gravity = norm(sim.def().gravity);
  d.sample_interval = 1.0 / rig.sampling_rate;
  d.gate_open_time = 0.0;
  d.drop_height = rig.drop_height;
  d.flow_fit_low = rig.flow_fit_low;
  d.flow_fit_high = rig.flow_fit_high;
  d.settle_window = rig.settle_window;
  d.onset.median_window = rig.median_window;
  return d;
}

}  // namespace

size_t grainsBelowHopper(const Simulation& sim, const HopperScene& scene) {
  const double z = scene.base_z - scene.reach;
  size_t n = 0;
  forEachGrain(sim, [&](const Vec3& x, const Vec3&, double) { n += x.z < z ? 1 : 0; });
  return n;
}

MassAccount accountMass(const Simulation& sim, const HopperScene& scene) {
  MassAccount a;
  const double top = scene.base_z - scene.reach;
  forEachGrain(sim, [&](const Vec3& x, const Vec3& v, double m) {
    ++a.filled;
    a.filled_kg += m;
    if (x.z >= top) {
      ++a.in_hopper;
      a.in_hopper_kg += m;
    } else if (x.z <= 0) {
      ++a.lost;
      a.lost_kg += m;
    } else if (std::abs(v.z) > kFlightSpeed) {
      ++a.in_flight;
      a.in_flight_kg += m;
    } else {
      ++a.on_platform;
      a.on_platform_kg += m;
    }
  });
  return a;
}

TimeSeries platformForce(const Simulation& sim, const HopperScene& scene, double gate_time,
                         double baseline) {
  const WallForceHistory& h = sim.wallForces().at(scene.platform_wall);
  const Vec3 normal = sim.def().walls.at(scene.platform_wall).normal;
  TimeSeries f{"force_time", "N", {}, {}};
  for (size_t k = 0; k < h.time.size(); ++k)
    if (h.time[k] >= gate_time - baseline - 1e-12)
      f.push(h.time[k] - gate_time, -dot(h.force[k], normal));
  return f;
}

void measureHopper(const Simulation& sim, const HopperScene& scene, const HopperRigDef& rig,
                   HopperOutcome& out) {
  out.mass = accountMass(sim, scene);
  out.force_time = platformForce(sim, scene, out.gate_time, rig.baseline_time);
  try {
    out.discharge = signals::analyseDischarge(out.force_time, dischargeSettings(sim, rig));
  } catch (const InputError& e) {
    out.warnings.push_back(std::string("no discharge analysis: ") + e.what());
  }
  out.hopper_surface = hopperSurface(sim, scene, rig);
  out.drained = measureDrainedAngle(out.hopper_surface, rig.window);
  const SphereSet below = spheresBetween(sim, 0.0, scene.base_z - scene.reach);
  out.pile_below = measurePileOf(below, 0.0, rig.profile_grid, rig.window, rig.radial_sectors);
}

HopperOutcome runHopper(const HopperScene& scene, const HopperRigDef& rig,
                        const HopperObserver& observer, std::unique_ptr<Simulation>* final_state) {
  HopperOutcome out;
  const auto t0 = std::chrono::steady_clock::now();
  auto s = std::make_unique<Simulation>(scene.def);
  out.fill_at_rest = runFillPhase(
      *s, [&](const Simulation& sim) { report(sim, HopperPhase::fill, observer); }, observer.every);
  out.fill = measureBulkDensity(*s, hopperRegion(scene, rig));
  out.gate_time = s->time();
  out.gate = gateTiming(scene, rig);
  out.fill_wall_time = secondsSince(t0);
  const auto t1 = std::chrono::steady_clock::now();
  out.definition = openedDef(scene, rig, out.gate_time);
  s->setWallMotion(scene.gate_wall, out.definition.walls[scene.gate_wall].motion);
  out.discharge_ended = runDischarge(*s, scene, rig, out.definition, observer, out);
  out.discharge_wall_time = secondsSince(t1);
  out.end_time = s->time();
  out.steps = s->stepCount();
  out.particles = s->particles().size();
  out.kinetic_energy = s->kineticEnergy();
  measureHopper(*s, scene, rig, out);
  checkOutcome(rig, out);
  if (final_state) *final_state = std::move(s);
  return out;
}

}  // namespace graintwin::sim::rigs
