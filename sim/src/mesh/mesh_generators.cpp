#include "graintwin/sim/mesh/mesh_generators.h"

#include <cmath>
#include <numbers>

#include "graintwin/core/error.h"

namespace graintwin::sim {

namespace {

// Corner soup helpers: triangles appended as 3 corners each, welded at the end.
void addTriangle(std::vector<Vec3>& soup, const Vec3& a, const Vec3& b, const Vec3& c, bool flip) {
  soup.push_back(a);
  soup.push_back(flip ? c : b);
  soup.push_back(flip ? b : c);
}

// Vertex k of a ring of radius r at height z; k taken modulo `segments` so that the seam
// vertices are bit-identical.
Vec3 ringPoint(double r, double z, int k, int segments) {
  const double angle = 2.0 * std::numbers::pi * double(k % segments) / double(segments);
  return {r * std::cos(angle), r * std::sin(angle), z};
}

void checkShape(double radius, int segments, int rings) {
  if (!(radius > 0) || segments < 3 || rings < 1)
    throw Error("mesh generator: need radius > 0, segments >= 3, rings >= 1", GT_CODE_LOCATION);
}

void cylinderSoup(double radius, double length, int segments, int rings, bool inward,
                  std::vector<Vec3>& soup) {
  checkShape(radius, segments, rings);
  if (!(length > 0)) throw Error("mesh generator: need length > 0", GT_CODE_LOCATION);
  for (int j = 0; j < rings; ++j) {
    const double z0 = length * j / rings, z1 = j + 1 == rings ? length : length * (j + 1) / rings;
    for (int k = 0; k < segments; ++k) {
      const Vec3 a = ringPoint(radius, z0, k, segments), b = ringPoint(radius, z0, k + 1, segments);
      const Vec3 c = ringPoint(radius, z1, k + 1, segments), d = ringPoint(radius, z1, k, segments);
      // Counter-clockwise seen from outside: a b c and a c d.
      addTriangle(soup, a, b, c, inward);
      addTriangle(soup, a, c, d, inward);
    }
  }
}

void diskSoup(double radius, double z, int segments, int rings, bool up, std::vector<Vec3>& soup) {
  checkShape(radius, segments, rings);
  const Vec3 centre{0, 0, z};
  for (int k = 0; k < segments; ++k) {
    const double r1 = rings == 1 ? radius : radius / rings;
    addTriangle(soup, centre, ringPoint(r1, z, k, segments), ringPoint(r1, z, k + 1, segments),
                !up);
  }
  for (int i = 1; i < rings; ++i) {
    const double r0 = radius * i / rings, r1 = i + 1 == rings ? radius : radius * (i + 1) / rings;
    for (int k = 0; k < segments; ++k) {
      const Vec3 a = ringPoint(r0, z, k, segments), b = ringPoint(r1, z, k, segments);
      const Vec3 c = ringPoint(r1, z, k + 1, segments), d = ringPoint(r0, z, k + 1, segments);
      // Counter-clockwise seen from +z: a b c and a c d.
      addTriangle(soup, a, b, c, !up);
      addTriangle(soup, a, c, d, !up);
    }
  }
}

}  // namespace

TriangleMesh makeCylinderMesh(double radius, double length, int segments, int rings,
                              bool inward_normals) {
  std::vector<Vec3> soup;
  cylinderSoup(radius, length, segments, rings, inward_normals, soup);
  return TriangleMesh::fromSoup(soup);
}

TriangleMesh makeDiskMesh(double radius, double z, int segments, int rings, bool normal_up) {
  std::vector<Vec3> soup;
  diskSoup(radius, z, segments, rings, normal_up, soup);
  return TriangleMesh::fromSoup(soup);
}

TriangleMesh makeDrumMesh(double radius, double length, int segments, int rings, int cap_rings,
                          bool inward_normals) {
  std::vector<Vec3> soup;
  cylinderSoup(radius, length, segments, rings, inward_normals, soup);
  // Inward: the base (z = 0) faces +z, the lid (z = length) faces -z.
  diskSoup(radius, 0.0, segments, cap_rings, inward_normals, soup);
  diskSoup(radius, length, segments, cap_rings, !inward_normals, soup);
  return TriangleMesh::fromSoup(soup);
}

TriangleMesh makeRectangleMesh(const Vec3& center, const Vec3& u_half, const Vec3& v_half,
                               const Vec3& normal, int nx, int ny) {
  const Vec3 uv = cross(u_half, v_half);
  if (nx < 1 || ny < 1 || !(norm(uv) > 0) || dot(uv, normal) == 0)
    throw Error("makeRectangleMesh: need nx, ny >= 1, u and v not parallel, normal off the plane",
                GT_CODE_LOCATION);
  const bool flip = dot(uv, normal) < 0;
  const auto point = [&](int i, int j) {
    return center + u_half * (2.0 * i / nx - 1.0) + v_half * (2.0 * j / ny - 1.0);
  };
  std::vector<Vec3> soup;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      addTriangle(soup, point(i, j), point(i + 1, j), point(i + 1, j + 1), flip);
      addTriangle(soup, point(i, j), point(i + 1, j + 1), point(i, j + 1), flip);
    }
  return TriangleMesh::fromSoup(soup);
}

}  // namespace graintwin::sim
