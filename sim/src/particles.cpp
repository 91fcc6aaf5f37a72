#include "graintwin/sim/particles.h"

#include <numbers>

#include "permute_array.h"

namespace graintwin::sim {

void ParticleArrays::resize(size_t n) {
  for (auto* v : {&position, &velocity, &omega, &velocity_half, &omega_half, &force, &torque,
                  &reference_position, &body_offset})
    v->resize(n);
  body.resize(n, -1);
  for (auto* v : {&radius, &inv_mass, &inv_inertia, &mass, &inv_rolling_inertia, &spin_resistance})
    v->resize(n);
  material.resize(n);
  id.resize(n);
}

void ParticleArrays::reserve(size_t n) {
  for (auto* v : {&position, &velocity, &omega, &velocity_half, &omega_half, &force, &torque,
                  &reference_position, &body_offset})
    v->reserve(n);
  for (auto* v : {&radius, &inv_mass, &inv_inertia, &mass, &inv_rolling_inertia, &spin_resistance})
    v->reserve(n);
  material.reserve(n);
  body.reserve(n);
  id.reserve(n);
}

void ParticleArrays::permute(const std::vector<std::int32_t>& new_to_old, int threads) {
  std::vector<Vec3> scratch3;
  for (auto* v : {&position, &velocity, &omega, &velocity_half, &omega_half, &force, &torque,
                  &reference_position, &body_offset})
    permuteArray(*v, new_to_old, threads, scratch3);
  permuteArray(body, new_to_old, threads);
  std::vector<double> scratch1;
  for (auto* v : {&radius, &inv_mass, &inv_inertia, &mass, &inv_rolling_inertia, &spin_resistance})
    permuteArray(*v, new_to_old, threads, scratch1);
  permuteArray(material, new_to_old, threads);
  permuteArray(id, new_to_old, threads);
}

void ParticleArrays::add(std::int64_t new_id, const Vec3& x, const Vec3& v, const Vec3& w, double r,
                         double density, std::int32_t mat, bool frozen) {
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double inertia = 0.4 * m * r * r;
  position.push_back(x);
  velocity.push_back(v);
  omega.push_back(w);
  velocity_half.push_back(v);
  omega_half.push_back(w);
  force.push_back({});
  torque.push_back({});
  spin_resistance.push_back(0);
  reference_position.push_back(x);
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(frozen ? 0.0 : 1.0 / m);
  inv_inertia.push_back(frozen ? 0.0 : 1.0 / inertia);
  inv_rolling_inertia.push_back(frozen ? 0.0 : 1.0 / (inertia + m * r * r));
  material.push_back(mat);
  id.push_back(new_id);
  body.push_back(-1);
  body_offset.push_back({});
}

void ParticleArrays::addMember(std::int64_t new_id, const Vec3& x, double r, double mass_share,
                               double rolling_inertia, std::int32_t mat, std::int32_t b,
                               const Vec3& offset) {
  add(new_id, x, {}, {}, r, 1.0, mat, false);
  mass.back() = mass_share;
  inv_mass.back() = 1.0 / mass_share;
  inv_inertia.back() = 0;  // the body integrates the rotation
  inv_rolling_inertia.back() = 1.0 / rolling_inertia;
  body.back() = b;
  body_offset.back() = offset;
}

}  // namespace graintwin::sim
