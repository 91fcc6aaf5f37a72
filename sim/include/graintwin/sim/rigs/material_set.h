// A bulk material as a rig uses it (datasets/materials/*.toml): the particle material, its
// interactions with itself and with the rig's boundary (perspex), the particle size and shape,
// and the stiffness the run uses. Combined with a rig description (rig_file.h) it gives a
// SimulationDef; the material file never names rig dimensions, the rig file never names
// material properties.
//
// Young's modulus and cohesion: the file states the modulus its cohesion energy density belongs
// to (`youngs_modulus_pa`, the seed's 2.43 GPa) and the modulus the run uses
// (`simulation_youngs_modulus_pa`, reduced for speed). The linear cohesion force C_e pi 2 R delta
// against the Hertz force 4/3 E* sqrt(R) delta^1.5 is the same curve in the scaled overlap
// delta' = k^(2/3) delta when E' = E / k and C_e' = C_e k^(-2/3), so the run uses
// C_e' = C_e (E'/E)^(2/3) (effectiveCohesion): gravity-loaded contacts then carry the same
// cohesive force at the same fraction of the Hertz force as at the seed's modulus.
#pragma once

#include <string>
#include <vector>

#include "graintwin/core/config.h"
#include "graintwin/sim/clump.h"
#include "graintwin/sim/material.h"
#include "graintwin/sim/size_distribution.h"

namespace graintwin::sim::rigs {

// One clumped-sphere shape of the material and its share of the particles.
struct ShapeShare {
  ClumpShapeDef shape;  // members in the shape's frame, m (only proportions matter)
  double fraction = 1;  // -, share of the particle count, > 0 (normalised over the shapes)
};

struct MaterialSet {
  std::string source;                   // the file it was read from
  MaterialDef particle;                 // the particle material, at the run's Young's modulus [Pa]
  double reference_youngs_modulus = 0;  // Pa, the modulus the cohesion C_e belongs to (seed)
  double loose_bulk_density = 0;        // kg/m^3, measured loose-poured bulk density (lab)
  double fill_bulk_density = 0;         // kg/m^3, bulk density expected of the DEM fill, for the
                                        //   particle count of a fill (default: loose_bulk_density)
  InteractionDef particle_particle;     // C_e at reference_youngs_modulus
  MaterialDef boundary;                 // the rig's walls (tube, hopper): perspex
  InteractionDef particle_boundary;     // C_e at reference_youngs_modulus
  RollingModelKind rolling_model = RollingModelKind::edem;
  CohesionModelKind cohesion_model = CohesionModelKind::none;
  SizeDistributionDef size;                // m, radius (clumps: volume-equivalent) after the scale
  double size_scale = 1;                   // -, factor applied to the measured sizes (seed: 4)
  std::vector<ShapeShare> shapes;          // empty: spheres
  std::vector<ShapeShare> defined_shapes;  // every [[particles.shape]], whatever the kind (the
                                           //   single-particle rigs pick one by name)
};

// Reads a material file's root table; errors name the file, line and key.
MaterialSet readMaterialSet(const ConfigTable& root);

// C_e for the run's modulus: C_e (E_run / E_ref)^(2/3) (see the header comment) [J/m^3].
double effectiveCohesion(double cohesion_energy_density, const MaterialSet& m);

// Mean radius of a size distribution [m] (number basis; the discrete classes' weighted mean).
double meanRadius(const SizeDistributionDef& size);
// Volume of a particle of radius r [m^3] averaged over the distribution (number basis).
double meanVolume(const SizeDistributionDef& size);

}  // namespace graintwin::sim::rigs
