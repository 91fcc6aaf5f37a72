#include "graintwin/sim/rigs/hopper_box_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "graintwin/core/error.h"
#include "graintwin/sim/mesh/mesh_generators.h"

namespace graintwin::sim::rigs {

namespace {

// Ray angles: `segments` evenly spaced plus the four corner directions, sorted, in [0, 2 pi).
std::vector<double> rayAngles(double width, double depth, int segments) {
  const double pi = std::numbers::pi;
  std::vector<double> a;
  for (int k = 0; k < segments; ++k) a.push_back(2 * pi * k / segments);
  const double c = std::atan2(depth, width);
  for (double corner : {c, pi - c, pi + c, 2 * pi - c}) a.push_back(corner);
  std::sort(a.begin(), a.end());
  std::vector<double> out;
  for (double v : a)
    if (out.empty() || v - out.back() > 1e-9) out.push_back(v);
  return out;
}

// Where the ray from the origin at `angle` leaves the rectangle.
Vec3 rectangleEdge(double width, double depth, double angle) {
  const double cx = std::cos(angle), cy = std::sin(angle);
  const double tx = std::abs(cx) > 1e-15 ? 0.5 * width / std::abs(cx) : 1e300;
  const double ty = std::abs(cy) > 1e-15 ? 0.5 * depth / std::abs(cy) : 1e300;
  const double t = std::min(tx, ty);
  return {t * cx, t * cy, 0};
}

void appendQuad(std::vector<Vec3>& soup, const Vec3& a, const Vec3& b, const Vec3& c,
                const Vec3& d) {
  for (const Vec3& v : {a, b, c, a, c, d}) soup.push_back(v);
}

void appendMesh(std::vector<Vec3>& soup, const TriangleMesh& m) {
  for (const auto& t : m.triangles())
    for (int k = 0; k < 3; ++k) soup.push_back(m.vertices()[t[k]]);
}

std::vector<Vec3> plateSoup(double width, double depth, double r, int segments) {
  const std::vector<double> angles = rayAngles(width, depth, segments);
  std::vector<Vec3> soup;
  for (size_t k = 0; k < angles.size(); ++k) {
    const double a0 = angles[k], a1 = angles[(k + 1) % angles.size()];
    const Vec3 p0{r * std::cos(a0), r * std::sin(a0), 0}, p1{r * std::cos(a1), r * std::sin(a1), 0};
    appendQuad(soup, p0, rectangleEdge(width, depth, a0), rectangleEdge(width, depth, a1), p1);
  }
  return soup;
}

}  // namespace

TriangleMesh makeHoledPlateMesh(double width, double depth, double opening_radius, int segments) {
  GT_ASSERT(segments >= 8 && opening_radius > 0 && 2 * opening_radius < std::min(width, depth));
  return TriangleMesh::fromSoup(plateSoup(width, depth, opening_radius, segments), {},
                                "hopper base");
}

TriangleMesh makeHopperBoxMesh(double width, double depth, double height, double opening_radius,
                               int segments, int rows) {
  GT_ASSERT(height > 0 && rows >= 1);
  std::vector<Vec3> soup = plateSoup(width, depth, opening_radius, segments);
  const double hw = 0.5 * width, hd = 0.5 * depth, hh = 0.5 * height;
  const Vec3 up{0, 0, hh};
  const int nx = std::max(1, static_cast<int>(std::lround(width / height * rows)));
  const int ny = std::max(1, static_cast<int>(std::lround(depth / height * rows)));
  // Walls at x = +-hw (spanning y) and y = +-hd (spanning x); normals into the hopper.
  appendMesh(soup, makeRectangleMesh({hw, 0, hh}, {0, hd, 0}, up, {-1, 0, 0}, ny, rows));
  appendMesh(soup, makeRectangleMesh({-hw, 0, hh}, {0, hd, 0}, up, {1, 0, 0}, ny, rows));
  appendMesh(soup, makeRectangleMesh({0, hd, hh}, {hw, 0, 0}, up, {0, -1, 0}, nx, rows));
  appendMesh(soup, makeRectangleMesh({0, -hd, hh}, {hw, 0, 0}, up, {0, 1, 0}, nx, rows));
  return TriangleMesh::fromSoup(soup, {}, "rectangular hopper");
}

}  // namespace graintwin::sim::rigs
