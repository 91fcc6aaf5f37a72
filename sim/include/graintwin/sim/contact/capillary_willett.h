// Capillary liquid bridge after Willett et al. (2000), closed form for the force of a pendular
// bridge of volume V between spheres at surface separation S:
//   F = 2 pi R gamma cos(theta) / (1 + 1.05 S^ + 2.5 S^^2),  S^ = S sqrt(R / V),
// with R = 2 R* (the radius for equal spheres, twice the sphere radius against a wall),
// gamma the surface tension and theta the contact angle. The bridge forms when the surfaces
// touch, acts across the gap as they separate, and ruptures at S_c = (1 + theta/2) V^(1/3)
// (Lian et al. 1993). While the spheres overlap the force stays at its S = 0 value.
// A bridge acting over a gap is what lets moist material pour loose (seed: 662 and 646 kg/m^3
// measured against 715-793 simulated with contact-only cohesion).
#pragma once

#include <cmath>
#include <numbers>

namespace graintwin::sim {

// Attractive force [N] (>= 0) at separation `gap` [m] (<= 0: touching or overlapping).
inline double capillaryBridgeForce(double surface_tension, double contact_angle, double radius,
                                   double volume, double gap) {
  const double s = gap > 0 ? gap * std::sqrt(radius / volume) : 0.0;
  return 2.0 * std::numbers::pi * radius * surface_tension * std::cos(contact_angle) /
         (1.0 + 1.05 * s + 2.5 * s * s);
}

// Separation [m] at which a bridge of volume `volume` [m^3] ruptures.
inline double capillaryRuptureDistance(double contact_angle, double volume) {
  return (1.0 + 0.5 * contact_angle) * std::cbrt(volume);
}

// Bridge volume [m^3] when the liquid comes from moisture: the liquid held by the two
// particles of solid volumes v_i, v_j [m^3] (v_j = 0 for a wall), shared among `bridges` per
// particle. Moisture content on a wet basis, mc = liquid mass / (liquid + solid mass).
inline double bridgeVolumeFromMoisture(double v_i, double v_j, double solid_density,
                                       double liquid_density, double moisture_wb, double bridges) {
  const double liquid_per_solid_volume = solid_density / liquid_density * moisture_wb / (1.0 - moisture_wb);
  return (v_i + v_j) * liquid_per_solid_volume / bridges;
}

struct CapillaryWillett {
  static constexpr const char* name = "capillary";
  static constexpr bool acts_at_distance = true;
};

}  // namespace graintwin::sim
