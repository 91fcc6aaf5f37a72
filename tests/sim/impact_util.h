// Normal and oblique binary impacts (sphere-plane, sphere-sphere) run through the engine, with
// the measurements the impact tests compare against analytic values.
#pragma once

#include <cmath>

#include "sim_test_util.h"

namespace gt_test {

struct ImpactSetup {
  MaterialDef sphere_material = softMaterial();
  MaterialDef other_material = softMaterial();  // the plane's or the second sphere's
  double radius = 2.5e-3;        // m, the (first) sphere
  double other_radius = 0;       // m, the second sphere; 0: a plane
  double normal_speed = 1;       // m/s, relative approach speed
  double tangential_speed = 0;   // m/s, along +x: the sphere's (plane), or the first's relative
                                 // to the second (two spheres, each moving half of it)
  Vec3 spin;                     // rad/s, the first sphere's angular velocity before the contact
  Vec3 other_spin;               // rad/s, the second sphere's
  bool limit_normal_force = false;  // InteractionDef::limit_normal_force of every interaction
  double restitution = 1;
  double mu_s = 0;
  double steps_per_contact = 1000;  // dt = elastic Hertz duration / this
};

struct ImpactResult {
  double dt = 0;
  double delta_max = 0;       // m, largest overlap seen
  double duration = 0;        // s, contact duration (overlap crossings interpolated)
  double contact_steps = 0;   // steps with overlap
  double rebound_normal = 0;  // m/s, separation speed along the normal after the contact
  Vec3 velocity;              // m/s, first sphere after the contact
  Vec3 omega;                 // rad/s, first sphere after the contact
  Vec3 other_velocity;        // m/s, second sphere after the contact (two spheres)
  Vec3 other_omega;           // rad/s, second sphere after the contact (two spheres)
};

// Effective quantities of the pair [Pa, m, kg].
struct PairEffective {
  double E_star, R_star, m_star;
};

inline PairEffective effective(const ImpactSetup& s) {
  const MaterialDef& a = s.sphere_material;
  const MaterialDef& b = s.other_material;
  const double E = 1 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                        (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
  const double m1 = sphereMass(a.density, s.radius);
  if (s.other_radius == 0) return {E, s.radius, m1};
  const double m2 = sphereMass(b.density, s.other_radius);
  return {E, s.radius * s.other_radius / (s.radius + s.other_radius), m1 * m2 / (m1 + m2)};
}

// Elastic Hertz impact: delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), t_c = 2.9432 delta_max / v.
inline double hertzMaxOverlap(const PairEffective& p, double v) {
  return std::pow(15 * p.m_star * v * v / (16 * p.E_star * std::sqrt(p.R_star)), 0.4);
}
inline double hertzDuration(const PairEffective& p, double v) { return 2.9432 * hertzMaxOverlap(p, v) / v; }

inline ImpactResult runImpact(const ImpactSetup& s) {
  const PairEffective pe = effective(s);
  ImpactResult r;
  r.dt = hertzDuration(pe, s.normal_speed) / s.steps_per_contact;
  SimulationDef d = baseDef(r.dt);
  d.rolling_model = RollingModelKind::none;
  d.expected_impact_speed = s.normal_speed + s.tangential_speed;
  d.max_speed = 100;
  const bool same = s.sphere_material.name == s.other_material.name;
  d.materials = {s.sphere_material};
  if (!same) d.materials.push_back(s.other_material);
  d.interactions = {interaction(s.sphere_material.name, s.sphere_material.name, s.mu_s, 0, s.restitution)};
  if (!same) {
    d.interactions.push_back(interaction(s.other_material.name, s.other_material.name, s.mu_s, 0, s.restitution));
    d.interactions.push_back(interaction(s.sphere_material.name, s.other_material.name, s.mu_s, 0, s.restitution));
  }
  for (InteractionDef& i : d.interactions) i.limit_normal_force = s.limit_normal_force;
  // Start a few steps before the contact.
  const double gap = 5 * r.dt * s.normal_speed;
  const bool plane_target = s.other_radius == 0;
  if (plane_target) {
    d.spheres = {sphere(s.sphere_material.name, {0, 0, s.radius + gap}, s.radius,
                        {s.tangential_speed, 0, -s.normal_speed}, s.spin)};
    d.walls = {plane("target", s.other_material.name, {0, 0, 0}, {0, 0, 1})};
  } else {
    // Head-on along z; each sphere moves with half of the relative speed.
    const double zb = -(s.other_radius + 0.5 * gap), za = s.radius + 0.5 * gap;
    const double half_t = 0.5 * s.tangential_speed, half_n = 0.5 * s.normal_speed;
    d.spheres = {sphere(s.sphere_material.name, {0, 0, za}, s.radius, {half_t, 0, -half_n}, s.spin),
                 sphere(s.other_material.name, {0, 0, zb}, s.other_radius, {-half_t, 0, half_n},
                        s.other_spin)};
  }
  Simulation sim(d);
  auto overlap = [&]() {
    const auto& p = sim.particles();
    const size_t a = indexOf(sim, 0);
    if (plane_target) return s.radius - p.position[a].z;
    const size_t b = indexOf(sim, 1);
    return s.radius + s.other_radius - norm(p.position[a] - p.position[b]);
  };
  double prev = overlap(), t_start = -1, t_end = -1;
  const long limit = static_cast<long>(20 * s.steps_per_contact) + 100;
  for (long k = 0; k < limit && t_end < 0; ++k) {
    const double t0 = sim.time();
    sim.step();
    const double cur = overlap();
    if (cur > 0) ++r.contact_steps;
    r.delta_max = std::max(r.delta_max, cur);
    // Crossings of zero overlap, linearly interpolated within the step.
    if (prev <= 0 && cur > 0) t_start = t0 + r.dt * (-prev) / (cur - prev);
    if (prev > 0 && cur <= 0 && t_start >= 0) t_end = t0 + r.dt * prev / (prev - cur);
    prev = cur;
  }
  r.duration = t_end - t_start;
  for (int k = 0; k < 3; ++k) sim.step();  // free flight: velocities are final
  const auto& p = sim.particles();
  const size_t a = indexOf(sim, 0);
  r.velocity = p.velocity[a];
  r.omega = p.omega[a];
  r.rebound_normal = plane_target ? p.velocity[a].z : p.velocity[a].z - p.velocity[indexOf(sim, 1)].z;
  if (!plane_target) {
    r.other_velocity = p.velocity[indexOf(sim, 1)];
    r.other_omega = p.omega[indexOf(sim, 1)];
  }
  if (t_end < 0) r.duration = -1;
  return r;
}

}  // namespace gt_test
