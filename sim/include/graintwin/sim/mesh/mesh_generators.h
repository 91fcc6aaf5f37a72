// Meshes of simple shapes, for tests, benchmarks and rigs built from primitives. All are
// welded (shared vertices and edges); normals follow the winding.
#pragma once

#include "graintwin/sim/mesh/triangle_mesh.h"

namespace graintwin::sim {

// Lateral surface of a cylinder about the z axis from z = 0 to z = `length` [m], of `radius`
// [m]: `segments` (>= 3) flat facets around, `rings` (>= 1) along, each quad split in two
// triangles (2 x segments x rings). Ring vertex k lies at angle 2 pi k / segments from +x, on
// the circle of `radius` (so the facets lie inside the circle; apothem radius cos(pi/segments)).
// Normals point to the axis when `inward_normals`, away from it otherwise. Open ends.
TriangleMesh makeCylinderMesh(double radius, double length, int segments, int rings,
                              bool inward_normals);

// Flat disk of `radius` [m] in the plane z = `z` [m] centred on the axis: a centre vertex and
// `rings` (>= 1) rings of `segments` vertices at the angles makeCylinderMesh uses, so a disk
// at z = 0 or z = length closes that cylinder. Normal +z when `normal_up`, else -z.
// segments x (2 rings - 1) triangles.
TriangleMesh makeDiskMesh(double radius, double z, int segments, int rings, bool normal_up);

// A closed drum: makeCylinderMesh plus the two end disks (`cap_rings` rings each), welded.
// With `inward_normals` every normal points into the drum.
TriangleMesh makeDrumMesh(double radius, double length, int segments, int rings, int cap_rings,
                          bool inward_normals);

// Parallelogram center +- u_half +- v_half [m], nx x ny quads (>= 1 each), each split in two
// triangles along its (-u, -v) -> (+u, +v) diagonal. `normal` only picks the side: triangle
// normals are +-(u_half x v_half)/|..| on the side of `normal`.
TriangleMesh makeRectangleMesh(const Vec3& center, const Vec3& u_half, const Vec3& v_half,
                               const Vec3& normal, int nx, int ny);

}  // namespace graintwin::sim
