// The free surface of the material in a rotating drum seen along its axis (observables.md):
// the upper envelope of the particles' silhouettes on a uniform grid across the drum, in the
// drum's frame (x horizontal from the axis, h up from the axis), and the dynamic angle: a line
// fit over the middle `chord_fraction` of the chord (the surface's extent between the two ends
// where it meets the wall). Particles in flight (no neighbour and no wall within reach) are left
// out, as a time-averaged image leaves them out.
#pragma once

#include <cstdint>
#include <vector>

#include "graintwin/sim/rigs/pile_measure.h"

namespace graintwin::sim::rigs {

struct DrumSurface {
  std::vector<double> x;                // m, drum frame, cell centres from -R to R
  std::vector<double> h;                // m, drum frame; NaN where no particle projects
  double angle = 0;                     // rad, |atan(slope)| of the fit
  double angle_stderr = 0;              // rad, from the fit's residuals
  double slope = 0;                     // -, dh/dx of the fit
  bool rises_to_right = false;          // the surface rises towards +x
  double fit_x_min = 0, fit_x_max = 0;  // m, the fitted part of the chord
  int points = 0;                       // grid points in the fit
  bool valid = false;                   // at least 3 points in the fit
};

// `spheres` in the drum frame (x horizontal, z up from the axis; y along the axis, unused),
// drum radius `radius` [m], grid spacing `grid` [m].
DrumSurface measureDrumSurface(const SphereSet& spheres, double radius, double grid,
                               double chord_fraction);

// Fits d.h against d.x over the middle `chord_fraction` of the chord (the extent of the cells
// with material); clears any earlier fit.
void fitDrumSurface(DrumSurface& d, double chord_fraction);

// The spheres of `spheres` that touch another particle or lie within `wall_gap` [m] of the
// drum's wall (radius `radius`): the bed without the particles in flight. `body` (empty: every
// sphere its own particle) gives each sphere's particle: the members of one clump do not count
// as touching each other, and a clump is kept whole when one of its members is in the bed.
SphereSet bedSpheres(const SphereSet& spheres, double radius, double wall_gap,
                     const std::vector<std::int64_t>& body = {});

}  // namespace graintwin::sim::rigs
