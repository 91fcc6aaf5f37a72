#include "graintwin/sim/rigs/incline_test.h"

#include <algorithm>
#include <cmath>

#include "graintwin/sim/simulation.h"

namespace graintwin::sim::rigs {

namespace {

Vec3 planeNormal(double tilt) {
  return {std::sin(tilt), 0, std::cos(tilt)};
}

// Down the slope for a plane of unit normal n turning about y: (n_z, 0, -n_x).
Vec3 downSlope(const Vec3& n) {
  return {n.z, 0, -n.x};
}

double tiltOf(const Vec3& n) {
  return std::atan2(n.x, n.z);
}

}  // namespace

SimulationDef inclineDef(const InclineRigDef& rig, const MaterialSet& m) {
  SimulationDef def;
  addRigMaterials(def, m);
  singleParticleShapes(def, m);
  WallDef plane;
  plane.name = "plane";
  plane.material = rig.plane == SurfaceKind::particle ? m.particle.name : m.boundary.name;
  plane.type = WallType::plane;
  plane.normal = planeNormal(rig.start_angle);
  MotionSegmentDef tilt;
  tilt.start = rig.settle_time;
  tilt.end = rig.settle_time + (rig.max_angle - rig.start_angle) / rig.tilt_rate;
  tilt.angular_velocity = {0, rig.tilt_rate, 0};
  plane.motion = {tilt};
  def.walls = {plane};
  def.seed = rig.run.seed;
  def.threads = rig.run.threads;
  def.snapshot_interval = rig.run.snapshot_interval;
  def.expected_impact_speed = rig.run.expected_impact_speed;
  const ParticleGeometry geo = particleGeometry(rig.particle, m, rig.orientation);
  const double r_min = *std::min_element(geo.radius.begin(), geo.radius.end());
  const double side = 0.1 + 4 * geo.bounding_radius;
  def.domain_min = {-side, -side, -side};
  def.domain_max = {side, side, side};
  const double m_star = geo.mass / static_cast<double>(geo.radius.size());
  const MaterialDef& wall = rig.plane == SurfaceKind::particle ? m.particle : m.boundary;
  def.dt = rigTimeStep(rig.run, m, wall, r_min, m_star, r_min);
  def.end_time = tilt.end + 0.1;
  return def;
}

namespace {

// The tilt phase's own state: where the particle was along the slope when the tilting started,
// and when the next sample of the series is due.
struct TiltTrack {
  double s0 = 0;           // m
  double next_sample = 0;  // s
};

RunPhase settlePhase(const InclineRigDef& rig) {
  RunPhase p;
  p.name = "settle";
  p.end_time = [&rig](const Simulation&) { return rig.settle_time; };
  return p;
}

// Samples the tilt and the slide every sample interval, to the slip (slid past slip_distance)
// or the end time.
RunPhase tiltPhase(const InclineRigDef& rig, InclineMeasurement& out, TiltTrack& track) {
  RunPhase p;
  p.name = "tilt";
  p.begin = [&track](Simulation& s) {
    track.s0 = dot(particlePosition(s), downSlope(s.walls()[0].def.normal));
    track.next_sample = s.time();
  };
  p.end_time = [](const Simulation& s) { return s.def().end_time; };
  p.done = [&rig, &out, &track](Simulation& s) {
    const Vec3 n = s.walls()[0].def.normal;
    const double slid = dot(particlePosition(s), downSlope(n)) - track.s0;
    if (s.time() >= track.next_sample) {
      out.tilt.push(s.time(), tiltOf(n));
      out.displacement.push(s.time(), slid);
      track.next_sample += rig.sample_interval;
    }
    if (slid <= rig.slip_distance) return false;
    out.slipped = true;
    out.slip_angle = tiltOf(n);
    out.friction = std::tan(out.slip_angle);
    out.slip_time = s.time();
    return true;
  };
  return p;
}

PhaseState tiltState(InclineMeasurement& out, TiltTrack& track) {
  PhaseState st;
  st.save = [&out, &track](StateBytesWriter& w) {
    w.pod(track.s0);
    w.pod(track.next_sample);
    w.vec(out.tilt.time);
    w.vec(out.tilt.value);
    w.vec(out.displacement.time);
    w.vec(out.displacement.value);
  };
  st.load = [&out, &track](StateBytesReader& r) {
    r.pod(track.s0);
    r.pod(track.next_sample);
    r.vec(out.tilt.time);
    r.vec(out.tilt.value);
    r.vec(out.displacement.time);
    r.vec(out.displacement.value);
  };
  return st;
}

}  // namespace

InclineMeasurement runIncline(const InclineRigDef& rig, const MaterialSet& m,
                              std::unique_ptr<Simulation>* final_state, const RunControl& control) {
  auto s = std::make_unique<Simulation>(inclineDef(rig, m));
  const Quaternion to_world = Quaternion::fromAxisAngle({0, 1, 0}, rig.start_angle);
  placeParticle(*s, rig.particle, m, to_world * rig.orientation, {}, planeNormal(rig.start_angle),
                0, {});
  InclineMeasurement out;
  out.input_friction = rig.plane == SurfaceKind::particle ? m.particle_particle.static_friction
                                                          : m.particle_boundary.static_friction;
  TiltTrack track;
  RunDriver driver({settlePhase(rig), tiltPhase(rig, out, track)}, tiltState(out, track));
  const DriverStop stop = driver.run(*s, control);
  out.phase = driver.phaseName();
  out.steps = s->stepCount();
  out.interrupted = stop == DriverStop::interrupted;
  if (!out.slipped && !out.interrupted) out.warnings.push_back("no slip up to plane.max_angle_deg");
  if (final_state) *final_state = std::move(s);
  return out;
}

}  // namespace graintwin::sim::rigs
