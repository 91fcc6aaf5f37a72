#include "graintwin/sim/rigs/hopper_run.h"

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

// What the phases keep besides the outcome: the grains below the hopper at the last count and
// when it last changed, the wall clocks.
struct DischargeTrack {
  size_t below = 0;
  double last_change = 0;  // s
  PhaseWallClock fill_clock, discharge_clock;
};

// The fill, then its bulk density in the hopper.
RunPhase fillPhase(const HopperScene& scene, const HopperRigDef& rig, HopperOutcome& out,
                   DischargeTrack& track) {
  return rigFillPhase([&scene, &rig, &out, &track](Simulation& s, bool at_rest) {
    out.fill_at_rest = at_rest;
    out.fill = measureBulkDensity(s, hopperRegion(scene, rig));
    track.fill_clock.stop();
    out.fill_wall_time = track.fill_clock.seconds();
  });
}

// From the gate opening to released.end_time, or the end of the discharge (checked every 100
// steps): no grain has left the hopper for flow_stop_time since the gate fully opened, and the
// kinetic energy is below released.rest_kinetic_energy. Sets out.last_exit_time.
RunPhase dischargePhase(const HopperScene& scene, const HopperRigDef& rig, HopperOutcome& out,
                        DischargeTrack& track) {
  RunPhase p;
  p.name = "discharge";
  p.begin = [&scene, &rig, &out, &track](Simulation& s) {
    track.discharge_clock.start();
    out.gate_time = s.time();
    out.gate = gateTiming(scene, rig);
    out.definition = openedDef(scene, rig, out.gate_time);
    s.setWallMotion(scene.gate_wall, out.definition.walls[scene.gate_wall].motion);
    track.below = grainsBelowHopper(s, scene);
    track.last_change = out.gate_time;
  };
  p.end_time = [&out](const Simulation&) { return out.definition.end_time; };
  p.done = [&scene, &rig, &out, &track](Simulation& s) {
    if (s.stepCount() % 100 != 0) return false;
    const size_t now = grainsBelowHopper(s, scene);
    if (now != track.below) {
      track.below = now;
      track.last_change = s.time();
    }
    const double quiet_since = std::max(track.last_change, out.gate_time + out.gate.fully_open);
    out.discharge_ended = s.time() - quiet_since >= rig.flow_stop_time &&
                          s.kineticEnergy() < out.definition.rest_kinetic_energy;
    return out.discharge_ended;
  };
  p.finish = [&out, &track](Simulation&) {
    out.last_exit_time = track.last_change - out.gate_time;
    track.discharge_clock.stop();
    out.discharge_wall_time = track.discharge_clock.seconds();
  };
  return p;
}

PhaseState hopperState(const HopperScene& scene, const HopperRigDef& rig, HopperOutcome& out,
                       DischargeTrack& track) {
  PhaseState st;
  st.save = [&out, &track](StateBytesWriter& w) {
    w.pod<std::uint8_t>(out.fill_at_rest);
    w.pod(out.fill);
    w.pod<std::uint8_t>(!out.definition.walls.empty());
    w.pod(out.gate_time);
    w.pod(out.gate);
    w.pod<std::uint64_t>(track.below);
    w.pod(track.last_change);
    track.fill_clock.save(w);
    track.discharge_clock.save(w);
  };
  st.load = [&scene, &rig, &out, &track](StateBytesReader& r) {
    std::uint8_t at_rest = 0, opened = 0;
    std::uint64_t below = 0;
    r.pod(at_rest);
    r.pod(out.fill);
    r.pod(opened);
    r.pod(out.gate_time);
    r.pod(out.gate);
    r.pod(below);
    r.pod(track.last_change);
    track.fill_clock.load(r);
    track.discharge_clock.load(r);
    out.fill_at_rest = at_rest != 0;
    out.fill_wall_time = track.fill_clock.seconds();
    track.below = static_cast<size_t>(below);
    if (opened) out.definition = openedDef(scene, rig, out.gate_time);
  };
  return st;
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
                        const HopperObserver& observer, std::unique_ptr<Simulation>* final_state,
                        const RunControl& control) {
  HopperOutcome out;
  DischargeTrack track;
  track.fill_clock.start();
  auto s = std::make_unique<Simulation>(scene.def);
  RunDriver driver({fillPhase(scene, rig, out, track), dischargePhase(scene, rig, out, track)},
                   hopperState(scene, rig, out, track));
  const RunControl c =
      withRigProgress(control, observer.every, [&](const Simulation& sim, const PhaseProgress& p) {
        report(sim, p.index == 0 ? HopperPhase::fill : HopperPhase::discharge, observer);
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
    measureHopper(*s, scene, rig, out);
    checkOutcome(rig, out);
  }
  if (final_state) *final_state = std::move(s);
  return out;
}

}  // namespace graintwin::sim::rigs
