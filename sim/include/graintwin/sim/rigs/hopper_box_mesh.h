// The rectangular flat-bottomed hopper as one triangle mesh: four vertical walls of inner size
// width (x) x depth (y) from z = 0 up `height`, and the flat base at z = 0 with a centred
// circular opening.
#pragma once

#include "graintwin/sim/mesh/triangle_mesh.h"

namespace graintwin::sim::rigs {

// The base plate [-width/2, width/2] x [-depth/2, depth/2] at z = 0 with a hole of
// `opening_radius` [m] (< half the smaller side) about the origin: `segments` (>= 8) rays from
// the hole's edge to the rectangle's edge (the four corners' directions among them), each pair
// of neighbouring rays a planar quad split in two triangles.
TriangleMesh makeHoledPlateMesh(double width, double depth, double opening_radius, int segments);

// The plate above and the four walls (one rectangle each, `rows` quads up), welded.
TriangleMesh makeHopperBoxMesh(double width, double depth, double height, double opening_radius,
                               int segments, int rows);

}  // namespace graintwin::sim::rigs
