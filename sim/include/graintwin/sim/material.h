// Materials and the interactions between them (definition structs with units, after Box2D).
#pragma once

#include <string>

#include "graintwin/sim/contact/contact_registry.h"

namespace graintwin::sim {

struct MaterialDef {
  std::string name;               // referenced by particles, walls and interactions
  double youngs_modulus = 1e7;    // Pa, > 0 (a reduced modulus is standard practice)
  double poisson_ratio = 0.35;    // -, in (-1, 0.5)
  double density = 1430;          // kg/m^3, > 0 (solid density of the particles)
};

// Coefficients between two materials (particle-particle or particle-wall).
struct InteractionDef {
  std::string material_a;        // name of a MaterialDef
  std::string material_b;        // name of a MaterialDef (may equal material_a)
  double static_friction = 0.5;  // -, mu_s >= 0
  double rolling_friction = 0;   // -, mu_r >= 0, in the convention of the rolling model
  double restitution = 0.5;      // -, CoR in (0, 1]
  double rolling_damping = 0.3;  // -, EPSD viscous damping ratio eta_r in [0, 1]
  // The damping never makes the normal force attractive (LIGGGHTS limitForce, LAMMPS
  // limit_damping; cohesion keeps its pull); the damping ratio is calibrated so that the
  // restitution is still `restitution` (physics.md, "Normal-force limit").
  bool limit_normal_force = false;
  double cohesion_energy_density = 0;  // J/m^3, linear cohesion C_e >= 0
  // Capillary bridge (cohesion model "capillary").
  double surface_tension = 0.072;      // N/m, gamma (water at 25 C), >= 0
  double contact_angle = 0;            // rad, theta in [0, pi/2)
  double bridge_volume = 0;            // m^3, fixed volume per bridge; 0: from moisture
  double moisture_content = 0;         // -, wet basis (liquid / total mass) in [0, 1)
  double liquid_density = 1000;        // kg/m^3, > 0
  double bridges_per_particle = 6;     // -, bridges sharing a particle's liquid, > 0
};

}  // namespace graintwin::sim
