// EPSD / "type C" rolling resistance (Ai et al. 2011): an elastic-plastic spring-dashpot on
// the relative rolling rotation. Spring stiffness k_r = 2.25 k_n mu_r^2 R*^2 (k_n the secant
// normal stiffness F_n,elastic/delta), limit M_max = mu_r |F_n| R*, viscous damping with
// ratio eta_r on the critical value 2 sqrt(I_r k_r), switched off at full mobilisation.
// History: the spring torque, rotated into the current tangent plane each step.
#pragma once

#include <cmath>

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

struct RollingEpsdInput {
  double mu_r = 0;            // -, rolling friction coefficient
  double damping_ratio = 0;   // -, eta_r, fraction of critical rolling damping
  double normal_force = 0;    // N, total normal force
  double normal_stiffness = 0;  // N/m, secant normal stiffness F_n,elastic / delta
  double R_star = 0;          // m, effective radius
  double I_r = 0;             // kg m^2, equivalent rolling inertia
  double dt = 0;              // s
};

// Torque [N m] on particle i (j receives the negative) for the relative angular velocity
// `omega_rel` = omega_i - omega_j [rad/s] and contact normal `n`. `spring` [N m] is updated.
inline Vec3 rollingTorqueEpsd(const RollingEpsdInput& in, const Vec3& n, const Vec3& omega_rel,
                              Vec3& spring) {
  const double k_r = 2.25 * in.normal_stiffness * in.mu_r * in.mu_r * in.R_star * in.R_star;
  const double m_max = in.mu_r * std::abs(in.normal_force) * in.R_star;
  // Rolling part of the relative rotation: its component in the tangent plane.
  const Vec3 w_roll = omega_rel - dot(omega_rel, n) * n;
  const double old_len2 = norm2(spring);
  if (old_len2 > 0) {
    spring -= dot(spring, n) * n;
    const double new_len2 = norm2(spring);
    if (new_len2 > 0) spring *= std::sqrt(old_len2 / new_len2);
  }
  spring -= k_r * in.dt * w_roll;
  const double len2 = norm2(spring);
  if (len2 >= m_max * m_max) {
    if (len2 > 0) spring *= m_max / std::sqrt(len2);
    return spring;  // fully mobilised: no damping
  }
  const double c_r = in.damping_ratio * 2.0 * std::sqrt(in.I_r * k_r);
  return spring - c_r * w_roll;
}

struct RollingEpsd {
  static constexpr const char* name = "epsd";
  static constexpr bool has_history = true;
};

struct RollingNone {
  static constexpr const char* name = "none";
  static constexpr bool has_history = false;
};

}  // namespace graintwin::sim
