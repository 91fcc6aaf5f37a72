#include "graintwin/sim/rigs/rig_setup.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "graintwin/sim/timestep.h"

namespace graintwin::sim::rigs {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

RigRunDef readRigRun(const ConfigTable& t, const RigRunDef& d, bool impact_speed_key) {
  RigRunDef r = d;
  r.dt = t.number("dt_s", d.dt, Range::nonNegative());
  r.rayleigh_fraction = t.number("rayleigh_fraction", d.rayleigh_fraction, Range::leftOpen(0, 1));
  r.collision_steps = t.number("collision_steps", d.collision_steps, Range::closed(10, 1e6));
  if (impact_speed_key)
    r.expected_impact_speed =
        t.number("expected_impact_speed_m_s", d.expected_impact_speed, Range::positive());
  r.seed = static_cast<std::uint64_t>(
      t.integer("seed", static_cast<long long>(d.seed), Range::nonNegative()));
  r.threads = static_cast<int>(t.integer("threads", d.threads, Range::closed(0, 1024)));
  r.snapshot_interval = t.number("snapshot_interval_s", d.snapshot_interval, Range::nonNegative());
  return r;
}

Quaternion readOrientation(const ConfigTable& t) {
  const bool axis = t.contains("axis") || t.contains("angle_deg");
  const bool euler = t.contains("euler_zyx_deg");
  if (axis && euler)
    t.fail("euler_zyx_deg", "give either axis and angle_deg or euler_zyx_deg, not both");
  if (euler) {
    const std::vector<double> a = t.numbers("euler_zyx_deg");
    if (a.size() != 3) t.fail("euler_zyx_deg", "expected [yaw, pitch, roll] in degrees");
    return (Quaternion::fromAxisAngle({0, 0, 1}, a[0] * kDeg) *
            Quaternion::fromAxisAngle({0, 1, 0}, a[1] * kDeg) *
            Quaternion::fromAxisAngle({1, 0, 0}, a[2] * kDeg))
        .normalized();
  }
  if (!axis) return {};
  const Vec3 v = t.vec3("axis");
  if (norm(v) <= 0) t.fail("axis", "the rotation axis must not be zero");
  const double angle = t.number("angle_deg", Range::closed(-360, 360)) * kDeg;
  return Quaternion::fromAxisAngle(v / norm(v), angle);
}

double addRigMaterials(SimulationDef& def, const MaterialSet& m) {
  def.materials = {m.particle, m.boundary};
  InteractionDef pp = m.particle_particle, pb = m.particle_boundary;
  pp.cohesion_energy_density = effectiveCohesion(pp.cohesion_energy_density, m);
  pb.cohesion_energy_density = effectiveCohesion(pb.cohesion_energy_density, m);
  def.interactions = {pp, pb};
  def.rolling_model = m.rolling_model;
  def.cohesion_model = m.cohesion_model;
  for (const auto& s : m.shapes) def.shapes.push_back(s.shape);
  return pp.cohesion_energy_density;
}

double rigTimeStep(const RigRunDef& run, const MaterialSet& m, const MaterialDef& wall,
                   double r_min, double m_star, double r_star) {
  if (run.dt > 0) return run.dt;
  const MaterialDef& p = m.particle;
  const double t_r = rayleighTime(r_min, p.density, p.youngs_modulus, p.poisson_ratio);
  const double e_star = 1.0 / ((1 - p.poisson_ratio * p.poisson_ratio) / p.youngs_modulus +
                               (1 - wall.poisson_ratio * wall.poisson_ratio) / wall.youngs_modulus);
  const double t_c = hertzCollisionTime(m_star, r_star, e_star, run.expected_impact_speed);
  return std::min(run.rayleigh_fraction * t_r, t_c / run.collision_steps);
}

}  // namespace graintwin::sim::rigs
