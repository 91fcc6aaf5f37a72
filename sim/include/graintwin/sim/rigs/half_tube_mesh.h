// One half of a split tube as a triangle mesh: the lateral surface of a cylinder about the z
// axis between two angles, for the swing-arm slump tester.
#pragma once

#include "graintwin/sim/mesh/triangle_mesh.h"

namespace graintwin::sim::rigs {

// Half of a tube of inner radius `inner_radius` [m] from z = 0 to `length` [m]: the side x > 0
// (`positive_x`) or x < 0, split by the plane x = 0. `facets` flat facets over the half (>= 2),
// placed so that their mid-lines lie on the inner radius (vertices at inner_radius /
// cos(pi / (2 facets))); `rings` (>= 1) rings along z; normals point to the axis.
TriangleMesh makeHalfTubeMesh(double inner_radius, double length, int facets, int rings,
                              bool positive_x);

}  // namespace graintwin::sim::rigs
