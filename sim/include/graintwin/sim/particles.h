// Particle state as structure of arrays, hot fields apart from cold ones. Indices change when
// the neighbour list reorders particles for locality; `id` is stable (input order).
#pragma once

#include <cstdint>
#include <vector>

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

struct ParticleArrays {
  // Hot: read or written every step.
  std::vector<Vec3> position;          // m
  // m/s; during the force pass, the predicted full-step value. A clump member keeps it between
  // steps too (its body holds the full-step motion; Simulation::snapshot() reports that).
  std::vector<Vec3> velocity;
  std::vector<Vec3> omega;             // rad/s, angular velocity (same convention)
  std::vector<Vec3> velocity_half;     // m/s, integrator's half-step velocity
  std::vector<Vec3> omega_half;        // rad/s, integrator's half-step angular velocity
  std::vector<Vec3> force;             // N, total force of the current step
  std::vector<Vec3> torque;            // N m, total torque about the centre
  std::vector<double> spin_resistance; // N m, EDEM rolling torque magnitude opposing the spin
  std::vector<double> radius;          // m
  std::vector<double> inv_mass;        // 1/kg, 0 for frozen particles
  std::vector<double> inv_inertia;     // 1/(kg m^2), 0 for frozen particles
  std::vector<std::int32_t> material;  // index into the simulation's materials
  std::vector<std::int32_t> body;      // clump body index, -1 for a free sphere
  // Cold.
  std::vector<Vec3> body_offset;       // m, member centre from the body's COM, principal frame
  std::vector<double> mass;            // kg (also for frozen particles)
  std::vector<double> inv_rolling_inertia;  // 1/(kg m^2): 1/(I + m r^2), EPSD, 0 if frozen
  std::vector<std::int64_t> id;        // stable particle id
  std::vector<Vec3> reference_position;  // m, position at the last neighbour-list build

  size_t size() const { return position.size(); }
  void resize(size_t n);
  // Reserves room for n particles in every array (no growth slack when the count is known).
  void reserve(size_t n);
  // Reorders every array: new index k holds what index new_to_old[k] held (on `threads`).
  void permute(const std::vector<std::int32_t>& new_to_old, int threads = 1);
  // Appends a sphere; frozen spheres never move (inverse mass and inertia 0).
  void add(std::int64_t id, const Vec3& x, const Vec3& v, const Vec3& w, double radius,
           double density, std::int32_t material, bool frozen);
  // Appends a member sphere of clump `body`: it carries `mass_share` [kg] (the body's mass over
  // its member count) in the contact law and moves with the body.
  void addMember(std::int64_t id, const Vec3& x, double radius, double mass_share,
                 double rolling_inertia, std::int32_t material, std::int32_t body, const Vec3& offset);
};

}  // namespace graintwin::sim
