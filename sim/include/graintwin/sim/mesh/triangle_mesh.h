// A welded triangle mesh in its own frame (m): shared vertices and edges, per-triangle unit
// normals from the vertex winding (counter-clockwise seen from the normal's side), areas,
// bounds, and the adjacency the contact search needs (edge -> triangles, vertex -> triangles,
// vertex -> neighbouring vertices).
//
// Reading and writing STL: stl.h. Generators (cylinder, rectangle, disk, drum):
// mesh_generators.h. Candidate search: mesh_grid.h. Sphere contacts: sphere_mesh_contact.h.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

// An axis-aligned box.
struct Aabb {
  Vec3 lo;  // m, smallest corner
  Vec3 hi;  // m, largest corner
};

// An edge shared by one or two triangles.
struct MeshEdge {
  std::array<std::int32_t, 2> vertices;   // vertex ids, smaller id first
  std::array<std::int32_t, 2> triangles;  // adjacent triangles; [1] = -1 on a boundary edge
};

// How corners of a triangle soup are merged into shared vertices.
struct WeldOptions {
  // Corners closer than this fraction of the bounding-box diagonal are one vertex (-, >= 0).
  // STL stores each corner as float, so coincident corners are usually bit-identical; 1e-8
  // merges them while keeping apart any features larger than 1e-8 of the mesh size.
  double relative_tolerance = 1e-8;
  // Triangles whose welded corners give (near) zero area are dropped rather than rejected.
  // Near zero: twice the area below 1e-12 times the square of the longest edge.
  bool drop_degenerate = true;
};

class TriangleMesh {
 public:
  using Triangle = std::array<std::int32_t, 3>;  // vertex ids, counter-clockwise

  TriangleMesh() = default;

  // From vertices [m] and triangles (vertex ids). Throws graintwin::InputError (file =
  // `source`) for an id out of range, a degenerate triangle (two equal ids or zero area) or an
  // edge shared by more than two triangles (non-manifold).
  TriangleMesh(std::vector<Vec3> vertices, std::vector<Triangle> triangles,
               const std::string& source = "");

  // From a triangle soup: corners[3 t + k] is corner k of triangle t [m]. Coincident corners
  // are welded (see WeldOptions); degenerate triangles are dropped or rejected as the options
  // say. `dropped`, when given, receives the soup indices of the triangles dropped.
  static TriangleMesh fromSoup(const std::vector<Vec3>& corners, const WeldOptions& options = {},
                               const std::string& source = "",
                               std::vector<std::int64_t>* dropped = nullptr);

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  const std::vector<MeshEdge>& edges() const { return edges_; }
  std::size_t triangleCount() const { return triangles_.size(); }

  const Vec3& vertex(std::int32_t v) const { return vertices_[v]; }
  const Triangle& triangle(std::int32_t t) const { return triangles_[t]; }
  // Edge ids of triangle t: [k] joins corners k and (k + 1) % 3.
  const std::array<std::int32_t, 3>& triangleEdges(std::int32_t t) const { return tri_edges_[t]; }
  // Unit normal of triangle t from its winding (-).
  const Vec3& normal(std::int32_t t) const { return normals_[t]; }
  // Area of triangle t (m^2).
  double area(std::int32_t t) const { return areas_[t]; }
  double totalArea() const;  // m^2
  // Bounding box of the vertices (m).
  const Aabb& bounds() const { return bounds_; }
  // Bounding box of triangle t (m).
  Aabb triangleBounds(std::int32_t t) const;
  // A sphere holding triangle t: centre at its centroid (m) and radius (m), for quick rejection.
  const Vec3& triangleCentre(std::int32_t t) const { return centres_[t]; }
  double triangleReach(std::int32_t t) const { return reaches_[t]; }

  // Triangles that have vertex v as a corner, in increasing order.
  const std::int32_t* vertexTriangles(std::int32_t v, int& count) const;
  // Vertices joined to v by an edge, in increasing order.
  const std::int32_t* vertexNeighbors(std::int32_t v, int& count) const;

  // Edges with one triangle (0 for a closed surface).
  std::int64_t boundaryEdgeCount() const;
  // Interior edges whose two triangles run through them in the same direction, i.e. whose
  // windings (and normals) disagree. 0 for a consistently oriented mesh.
  std::int64_t inconsistentEdgeCount() const { return inconsistent_edges_; }

 private:
  void buildGeometry(const std::string& source);
  void buildEdges(const std::string& source);
  void buildVertexAdjacency();

  std::vector<Vec3> vertices_;
  std::vector<Triangle> triangles_;
  std::vector<std::array<std::int32_t, 3>> tri_edges_;
  std::vector<MeshEdge> edges_;
  std::vector<Vec3> normals_;
  std::vector<double> areas_;
  std::vector<Vec3> centres_;
  std::vector<double> reaches_;
  Aabb bounds_;
  // CSR: vertex v's triangles are vt_index_[vt_start_[v] .. vt_start_[v + 1]).
  std::vector<std::int32_t> vt_start_, vt_index_;
  std::vector<std::int32_t> vv_start_, vv_index_;
  std::int64_t inconsistent_edges_ = 0;
};

// Merges points closer than `tolerance` [m] into one: returns, per point, the index of its
// vertex in `welded` (numbered in order of first appearance). Deterministic.
std::vector<std::int32_t> weldPoints(const std::vector<Vec3>& points, double tolerance,
                                     std::vector<Vec3>& welded);

}  // namespace graintwin::sim
