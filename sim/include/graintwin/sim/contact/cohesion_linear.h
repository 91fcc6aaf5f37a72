// EDEM linear cohesion (V1), the seed's model: an extra attractive normal force while in
// contact, F_c = C_e pi r^2 with r^2 = 2 R h (seed Eqs. 1-2), h the normal overlap and R the
// particle radius for a particle-wall contact, 2 R* for particle-particle (equal to the radius
// for equal spheres). C_e is the cohesion energy density [J/m^3] (seed: 1.75e6 - 3e6).
#pragma once

#include <numbers>

namespace graintwin::sim {

// Attractive force [N] (a magnitude, >= 0) for overlap `overlap` [m].
inline double linearCohesionForce(double energy_density, double radius, double overlap) {
  return energy_density * std::numbers::pi * 2.0 * radius * overlap;
}

// Rumpf's tensile strength (seed Eq. 3) of a packing bonded by a force F [N] per contact:
// sigma = (1 - eps)/eps * F/d^2 [Pa] for voidage eps and diameter d [m].
inline double rumpfTensileStrength(double bond_force, double voidage, double diameter) {
  return (1.0 - voidage) / voidage * bond_force / (diameter * diameter);
}

// The C_e [J/m^3] that gives tensile strength `sigma` [Pa] through Rumpf's relation with the
// linear-cohesion bond F = C_e pi 2 R h of spheres of diameter d [m] at overlap h [m]
// (R = d/2 for equal spheres).
inline double cohesionEnergyFromTensileStrength(double sigma, double voidage, double diameter,
                                                double overlap) {
  const double bond_force = sigma * voidage / (1.0 - voidage) * diameter * diameter;
  return bond_force / (std::numbers::pi * diameter * overlap);
}

struct CohesionLinear {
  static constexpr const char* name = "linear";
  static constexpr bool acts_at_distance = false;
};

struct CohesionNone {
  static constexpr const char* name = "none";
  static constexpr bool acts_at_distance = false;
};

}  // namespace graintwin::sim
