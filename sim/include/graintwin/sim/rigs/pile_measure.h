// A pile measured on simulated particles as the lab measures it (observables.md): the side
// view a camera on the horizontal axis sees (upper envelope of the silhouettes projected on
// the vertical plane through the axis, on a uniform grid), the azimuthally averaged h(r), and
// the flank fit of core's measurePile.
#pragma once

#include <vector>

#include "graintwin/core/pile_profile.h"
#include "graintwin/core/vec3.h"

namespace graintwin::sim {
class Simulation;
}

namespace graintwin::sim::rigs {

// Spheres to measure: centres [m] and radii [m].
struct SphereSet {
  std::vector<Vec3> centre;    // m
  std::vector<double> radius;  // m
};

// The moving particles of `sim` whose centres lie above `base_z` [m] (frozen base grains and
// spilled grains below the base are left out).
SphereSet pileSpheres(const Simulation& sim, double base_z);

// Side view: h(u) = max over spheres of z + sqrt(r^2 - (u - u_c)^2) - base_z on the grid
// u = k * grid [m] covering the silhouettes, u = x for a camera looking along y
// (`view_along_y`), u = y otherwise; 0 where no sphere projects.
PileProfile sideViewProfile(const SphereSet& s, double base_z, double grid, bool view_along_y);

// Azimuthally averaged surface h(r) about the axis (ax, ay) [m]: in each of `sectors` sectors
// and radial bin [k grid, (k+1) grid), the highest sphere top above base_z (0 when empty);
// h(r) is the mean over the sectors, r the bin centres.
PileProfile radialProfile(const SphereSet& s, double ax, double ay, double base_z, double grid,
                          int sectors);

// All pile observables of the side view (SI), and the profile re-centred on the axis.
struct PileMeasurement {
  PileObservables side;  // from measurePile on the side view along y
  PileProfile profile;   // m, side view, x relative to the pile axis
  PileProfile radial;    // m, h(r) about the axis found from both side views
  double axis_y = 0;     // m, the axis' y from the side view along x
};

PileMeasurement measurePileOf(const SphereSet& s, double base_z, double grid,
                              const FlankWindow& window, int sectors);

}  // namespace graintwin::sim::rigs
