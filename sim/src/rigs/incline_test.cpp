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

InclineMeasurement runIncline(const InclineRigDef& rig, const MaterialSet& m,
                              std::unique_ptr<Simulation>* final_state) {
  auto s = std::make_unique<Simulation>(inclineDef(rig, m));
  const Quaternion to_world = Quaternion::fromAxisAngle({0, 1, 0}, rig.start_angle);
  placeParticle(*s, rig.particle, m, to_world * rig.orientation, {}, planeNormal(rig.start_angle),
                0, {});
  InclineMeasurement out;
  out.input_friction = rig.plane == SurfaceKind::particle ? m.particle_particle.static_friction
                                                          : m.particle_boundary.static_friction;
  const double end = s->def().end_time;
  while (s->time() + 0.5 * s->dt() < rig.settle_time) s->step();
  const Vec3 n0 = s->walls()[0].def.normal;
  const double s0 = dot(particlePosition(*s), downSlope(n0));
  double next_sample = s->time();
  while (s->time() + 0.5 * s->dt() < end) {
    s->step();
    const Vec3 n = s->walls()[0].def.normal;
    const double slid = dot(particlePosition(*s), downSlope(n)) - s0;
    if (s->time() >= next_sample) {
      out.tilt.push(s->time(), tiltOf(n));
      out.displacement.push(s->time(), slid);
      next_sample += rig.sample_interval;
    }
    if (slid > rig.slip_distance) {
      out.slipped = true;
      out.slip_angle = tiltOf(n);
      out.friction = std::tan(out.slip_angle);
      out.slip_time = s->time();
      break;
    }
  }
  if (!out.slipped) out.warnings.push_back("no slip up to plane.max_angle_deg");
  out.steps = s->stepCount();
  if (final_state) *final_state = std::move(s);
  return out;
}

}  // namespace graintwin::sim::rigs
