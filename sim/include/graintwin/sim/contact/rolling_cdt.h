// LIGGGHTS `cdt` rolling friction (constant directional torque on the relative rotation):
// M = mu_r |F_n,elastic| R* (omega_i - omega_j)/|omega_i - omega_j|, applied -M to i, +M to j.
// For two equal spheres R* = R/2: the same mu_r gives half the EDEM torque.
#pragma once

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

// Torque [N m] on particle i; particle j receives the negative.
inline Vec3 rollingTorqueCdt(double mu_r, double elastic_normal_force, double R_star,
                             const Vec3& omega_rel) {
  const double w2 = norm2(omega_rel);
  if (w2 == 0) return {};
  return omega_rel * (-mu_r * elastic_normal_force * R_star / std::sqrt(w2));
}

struct RollingCdt {
  static constexpr const char* name = "cdt";
  static constexpr bool has_history = false;
};

}  // namespace graintwin::sim
