// Hertz-Mindlin (no slip) normal and tangential kernels, as EDEM and LIGGGHTS define them
// (shared/reference/physics.md). Small stateless functions of the contact geometry and the
// interaction's coefficients, SI units; each is tested alone against its analytic result.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

// 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j   [Pa]
inline double effectiveYoungsModulus(double E_i, double nu_i, double E_j, double nu_j) {
  return 1.0 / ((1 - nu_i * nu_i) / E_i + (1 - nu_j * nu_j) / E_j);
}

// 1/G* = 2(2-nu_i)(1+nu_i)/E_i + 2(2-nu_j)(1+nu_j)/E_j   [Pa]
inline double effectiveShearModulus(double E_i, double nu_i, double E_j, double nu_j) {
  return 1.0 / (2 * (2 - nu_i) * (1 + nu_i) / E_i + 2 * (2 - nu_j) * (1 + nu_j) / E_j);
}

// beta = ln(e) / sqrt(ln(e)^2 + pi^2), for 0 < e <= 1 (beta = 0 at e = 1).
inline double dampingRatio(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

// Hertz elastic normal force 4/3 E* sqrt(R*) delta^1.5 [N] for overlap delta [m].
inline double hertzNormalForce(double E_star, double R_star, double delta) {
  return 4.0 / 3.0 * E_star * std::sqrt(R_star * delta) * delta;
}

// Hertz-Mindlin damping coefficient -2 sqrt(5/6) beta sqrt(S m*) [N s/m] for a stiffness S
// [N/m]; positive since beta <= 0. The damping force is -coefficient * relative velocity.
inline double hertzDampingCoefficient(double beta, double stiffness, double m_star) {
  return -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(stiffness * m_star);
}

// Coefficients of one interaction (a pair of materials), resolved once per simulation.
struct HertzMindlinCoefficients {
  double E_star = 0;  // Pa, effective Young's modulus
  double G_star = 0;  // Pa, effective shear modulus
  double beta = 0;    // -, damping ratio from the restitution coefficient (<= 0)
  double mu_s = 0;    // -, static (Coulomb) friction coefficient
  // -, damping ratio of the tangential force (<= 0): beta without the normal-force limit, where
  // the limit recalibrates beta (the normal damping) only
  double beta_t = 0;
  // N, the least total normal force before cohesion: 0 with the normal-force limit, -infinity
  // without (the damping may then pull at the end of a contact)
  double min_normal = -std::numeric_limits<double>::infinity();
};

// The result of the normal and tangential kernels for one contact.
struct HertzMindlinForce {
  double normal = 0;   // N, signed normal force along n (positive repulsive)
  double elastic = 0;  // N, elastic part of `normal` (>= 0)
  Vec3 tangential;     // N, tangential force on particle i
};

// Normal and tangential Hertz-Mindlin force on particle i for overlap `delta` [m], contact
// normal `n` (unit, from j to i), relative velocity of i's contact point to j's `v_rel`
// [m/s], effective radius `R_star` [m] and mass `m_star` [kg], and time step `dt` [s].
// `shear` [m] is the tangential spring's history: rotated into the current tangent plane,
// incremented by v_t dt, and rescaled when the Coulomb cap |F_t| <= mu_s (|F_n| + F_c) is
// reached, F_c >= 0 [N] being an attractive (cohesive) normal load.
inline HertzMindlinForce hertzMindlin(const HertzMindlinCoefficients& c, double delta, const Vec3& n,
                                      const Vec3& v_rel, double R_star, double m_star, double dt,
                                      Vec3& shear, double cohesive_load = 0.0) {
  HertzMindlinForce out;
  const double a = std::sqrt(R_star * delta);  // contact radius
  const double S_n = 2.0 * c.E_star * a;
  const double S_t = 8.0 * c.G_star * a;
  const double vn = dot(v_rel, n);
  out.elastic = 4.0 / 3.0 * c.E_star * a * delta;
  out.normal =
      std::max(out.elastic - hertzDampingCoefficient(c.beta, S_n, m_star) * vn, c.min_normal);

  const Vec3 v_t = v_rel - vn * n;
  // Rotate the spring into the current tangent plane, keeping its length.
  const double old_len2 = norm2(shear);
  if (old_len2 > 0) {
    shear -= dot(shear, n) * n;
    const double new_len2 = norm2(shear);
    if (new_len2 > 0) shear *= std::sqrt(old_len2 / new_len2);
  }
  shear += v_t * dt;
  Vec3 f_spring = -S_t * shear;
  const Vec3 f_damp = -hertzDampingCoefficient(c.beta_t, S_t, m_star) * v_t;
  Vec3 ft = f_spring + f_damp;
  const double ft2 = norm2(ft);
  const double cap = c.mu_s * (std::abs(out.normal) + cohesive_load);
  if (ft2 > cap * cap) {
    // Sliding: the force is capped at mu |F_n| and the spring shortened to carry it alone.
    ft *= cap / std::sqrt(ft2);
    shear = ft * (-1.0 / S_t);
  }
  out.tangential = ft;
  return out;
}

}  // namespace graintwin::sim
