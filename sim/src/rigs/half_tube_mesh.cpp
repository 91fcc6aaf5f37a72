#include "graintwin/sim/rigs/half_tube_mesh.h"

#include <cmath>
#include <numbers>

#include "graintwin/core/error.h"

namespace graintwin::sim::rigs {

TriangleMesh makeHalfTubeMesh(double inner_radius, double length, int facets, int rings,
                              bool positive_x) {
  GT_ASSERT(inner_radius > 0 && length > 0 && facets >= 2 && rings >= 1);
  const double pi = std::numbers::pi;
  const double vertex_radius = inner_radius / std::cos(pi / (2.0 * facets));
  const double start = positive_x ? -0.5 * pi : 0.5 * pi;
  std::vector<Vec3> vertices;
  for (int j = 0; j <= rings; ++j)
    for (int k = 0; k <= facets; ++k) {
      const double a = start + pi * k / facets;
      vertices.push_back(
          {vertex_radius * std::cos(a), vertex_radius * std::sin(a), length * j / rings});
    }
  auto id = [facets](int k, int j) { return static_cast<std::int32_t>(j * (facets + 1) + k); };
  std::vector<TriangleMesh::Triangle> triangles;
  for (int j = 0; j < rings; ++j)
    for (int k = 0; k < facets; ++k) {
      // (a, b, c) counter-clockwise seen from outside; reversed for normals to the axis.
      const std::int32_t a = id(k, j), b = id(k + 1, j), c = id(k + 1, j + 1), d = id(k, j + 1);
      triangles.push_back({a, c, b});
      triangles.push_back({a, d, c});
    }
  return TriangleMesh(std::move(vertices), std::move(triangles), "half tube");
}

}  // namespace graintwin::sim::rigs
