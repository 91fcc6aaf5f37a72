// Contacts of a sphere with a triangle mesh, each surface feature counted once.
//
// For every candidate triangle the closest point is found (closest_point.h) and classified as
// face interior, edge or vertex. Then, so that a smooth or flat surface acts like one surface:
//  - an edge or vertex reached from several triangles is one contact (keyed by its id);
//  - an edge or vertex contact is dropped when a triangle around it has a face contact, or when
//    its point is not a local minimum of the distance over the surface (the direction to the
//    centre points into an adjacent triangle or along an adjacent edge, beyond 1e-10 in cosine):
//    then another feature is closer and gives the contact;
//  - contacts at the same point (within 1e-8 of the radius) with the same normal (to 1e-12 in
//    cosine) are one, the face kept before an edge, an edge before a vertex.
// So a sphere over a flat mesh sees exactly one contact wherever it is, as over a plane
// (including over shared edges and vertices); in a concave crease it sees the two faces; over a
// convex edge or corner, one edge or vertex contact.
//
// The surface is two-sided: the normal points from the surface to the centre on whichever side
// the centre is; triangle normals only orient face contacts when the centre lies in the plane.
#pragma once

#include <cstdint>

#include "graintwin/core/vec3.h"
#include "graintwin/sim/mesh/triangle_mesh.h"

namespace graintwin::sim {

struct MeshContact {
  Vec3 point;                 // m, closest point on the surface (mesh frame)
  Vec3 normal;                // -, unit, from the surface to the centre
  double distance = 0;        // m, centre to point (> 0 unless the centre is on the surface)
  int kind = 0;               // 0 face interior, 1 edge, 2 vertex
  std::int64_t feature = 0;   // triangle index (face), edge id (edge) or vertex id (vertex)
  std::int32_t triangle = 0;  // a triangle the feature belongs to (the lowest-indexed one found)
};

// Contacts of the sphere with centre `x` (mesh frame) and `radius` [m] with the triangles
// `candidates[0 .. count)` of `mesh` (e.g. from MeshGrid::candidates with reach >= radius):
// those closer than `radius`. To catch near contacts too, pass radius + skin. Writes at most
// `max_out` contacts (the closest ones when more are found) sorted by (kind, feature) and
// returns how many it wrote. Thread-safe.
int sphereMeshContacts(const TriangleMesh& mesh, const std::int32_t* candidates, int count,
                       const Vec3& x, double radius, MeshContact* out, int max_out);

}  // namespace graintwin::sim
