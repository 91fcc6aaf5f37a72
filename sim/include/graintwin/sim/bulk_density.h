// Loose-poured bulk density as observables.md defines it: the mass of the fill in a vertical
// container region over (cross-section x fill height), the fill height being the mean height
// of the top surface.
#pragma once

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

class Simulation;

struct ContainerRegion {
  bool cylinder = true;       // vertical cylinder (true) or box
  Vec3 base_center;           // m, cylinder: centre of the bottom (the base surface height)
  double radius = 0;          // m, cylinder inner radius
  Vec3 box_min, box_max;      // m, box (box_min.z is the base surface height)
};

struct BulkDensity {
  double density = 0;      // kg/m^3, mass / (area x fill height)
  double mass = 0;         // kg, of the particles whose centres lie in the region
  double fill_height = 0;  // m, mean top-surface height above the base
  double area = 0;         // m^2, cross-section
  int columns = 0;         // surface samples averaged for the fill height
};

// Frozen particles (a granular base) are not counted.
BulkDensity measureBulkDensity(const Simulation& simulation, const ContainerRegion& region);

}  // namespace graintwin::sim
