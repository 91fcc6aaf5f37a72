// EDEM "standard rolling friction" (Zhou et al. 1999), the seed's model and the default:
// a constant directional torque on each particle, tau_i = -mu_r |F_n| R_i omega_i/|omega_i|,
// with R_i the distance from particle i's centre to the contact point. No history.
//
// Every contact's torque on particle i points along -omega_i, so the engine sums the
// magnitudes per particle and applies them in the integrator as a friction on the spin: the
// torque reduces |omega_i| and, like Coulomb friction, at most stops it, never reverses it.
// Applied naively, the torque flips sign every step once omega_i is near zero, and a settled
// bed keeps "boiling" (a bottom sphere of a 20-layer bed gains 0.2 rad/s of spurious spin per
// 1e-5 s step); with the limiter piles and beds come to rest.
#pragma once

#include <cmath>

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

// Magnitude [N m] of the resisting torque of one contact: mu_r |F_n| R_i.
inline double rollingResistanceEdem(double mu_r, double normal_force, double arm) {
  return mu_r * std::abs(normal_force) * arm;
}

// Applies a resisting torque of magnitude `torque` [N m] for `dt` [s] to a spin `omega`
// [rad/s] of a body with inverse inertia `inv_inertia` [1/(kg m^2)]: |omega| decreases by
// dt torque inv_inertia, stopping at zero.
inline void applyRollingResistance(Vec3& omega, double torque, double inv_inertia, double dt) {
  const double drop = dt * torque * inv_inertia;
  if (drop <= 0) return;
  const double w = norm(omega);
  omega = w <= drop ? Vec3{} : omega * ((w - drop) / w);
}

struct RollingEdem {
  static constexpr const char* name = "edem";
  static constexpr bool has_history = false;
  static constexpr bool resists_spin = true;  // summed magnitudes, applied by the integrator
};

}  // namespace graintwin::sim
