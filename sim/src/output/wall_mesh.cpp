#include "graintwin/sim/output/wall_mesh.h"

#include <cmath>
#include <numbers>

namespace graintwin::sim {

namespace {

// Two unit vectors completing `n` to a right-handed orthonormal frame (u, v, n).
void tangents(const Vec3& n, Vec3& u, Vec3& v) {
  const Vec3 a = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  u = normalizedOrZero(cross(a, n));
  v = cross(n, u);
}

// Keeps the part of `polygon` where dot(x, axis) * sign <= limit * sign (Sutherland-Hodgman).
std::vector<Vec3> clipHalfSpace(const std::vector<Vec3>& polygon, const Vec3& axis, double limit,
                                double sign) {
  std::vector<Vec3> out;
  const size_t n = polygon.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec3& a = polygon[k];
    const Vec3& b = polygon[(k + 1) % n];
    const double da = sign * (dot(a, axis) - limit), db = sign * (dot(b, axis) - limit);
    if (da <= 0) out.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

Vec3 circlePoint(const Vec3& centre, const Vec3& u, const Vec3& v, double r, int k) {
  const double phi = 2 * std::numbers::pi * k / kCircleSegments;
  return centre + u * (r * std::cos(phi)) + v * (r * std::sin(phi));
}

std::int64_t appendCircle(PolyMesh& mesh, const Vec3& centre, const Vec3& u, const Vec3& v,
                          double r) {
  const auto first = static_cast<std::int64_t>(mesh.points.size());
  for (int k = 0; k < kCircleSegments; ++k) mesh.points.push_back(circlePoint(centre, u, v, r, k));
  return first;
}

// Quads between two circles of kCircleSegments points starting at a and b.
void appendBand(PolyMesh& mesh, std::int64_t a, std::int64_t b, std::int32_t index) {
  for (int k = 0; k < kCircleSegments; ++k) {
    const int k1 = (k + 1) % kCircleSegments;
    mesh.polys.push_back({a + k, a + k1, b + k1, b + k});
    mesh.wall.push_back(index);
  }
}

void appendPolygon(PolyMesh& mesh, const std::vector<Vec3>& polygon, std::int32_t index) {
  if (polygon.size() < 3) return;
  std::vector<std::int64_t> ids;
  for (const auto& p : polygon) {
    ids.push_back(static_cast<std::int64_t>(mesh.points.size()));
    mesh.points.push_back(p);
  }
  mesh.polys.push_back(ids);
  mesh.wall.push_back(index);
}

}  // namespace

std::vector<Vec3> clipPlaneToBox(const Vec3& point, const Vec3& normal, const Vec3& lo,
                                 const Vec3& hi) {
  const Vec3 n = normalizedOrZero(normal);
  const Vec3 centre = (lo + hi) * 0.5;
  const Vec3 c = centre - n * dot(centre - point, n);
  const double half = norm(hi - lo) + norm(c - centre);
  Vec3 u, v;
  tangents(n, u, v);
  std::vector<Vec3> polygon{c - u * half - v * half, c + u * half - v * half,
                            c + u * half + v * half, c - u * half + v * half};
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double los[3] = {lo.x, lo.y, lo.z}, his[3] = {hi.x, hi.y, hi.z};
  for (int a = 0; a < 3 && !polygon.empty(); ++a) {
    polygon = clipHalfSpace(polygon, axes[a], his[a], 1.0);
    if (!polygon.empty()) polygon = clipHalfSpace(polygon, axes[a], los[a], -1.0);
  }
  return polygon.size() >= 3 ? polygon : std::vector<Vec3>{};
}

void appendWallMesh(const WallDef& wall, std::int32_t index, const Vec3& lo, const Vec3& hi,
                    PolyMesh& mesh) {
  const Vec3 n = normalizedOrZero(wall.normal);
  Vec3 u, v;
  tangents(n, u, v);
  switch (wall.type) {
    case WallType::plane:
      appendPolygon(mesh, clipPlaneToBox(wall.point, n, lo, hi), index);
      break;
    case WallType::disk: {
      std::vector<Vec3> polygon;
      for (int k = 0; k < kCircleSegments; ++k)
        polygon.push_back(circlePoint(wall.point, u, v, wall.radius, k));
      appendPolygon(mesh, polygon, index);
      break;
    }
    case WallType::annulus: {
      const std::int64_t inner = appendCircle(mesh, wall.point, u, v, wall.inner_radius);
      const std::int64_t outer = appendCircle(mesh, wall.point, u, v, wall.radius);
      appendBand(mesh, inner, outer, index);
      break;
    }
    case WallType::cylinder: {
      const std::int64_t base = appendCircle(mesh, wall.point, u, v, wall.radius);
      const std::int64_t top = appendCircle(mesh, wall.point + n * wall.length, u, v, wall.radius);
      appendBand(mesh, base, top, index);
      break;
    }
  }
}

void appendMeshWall(const MeshWallState& mesh, std::int32_t index, PolyMesh& out) {
  if (!mesh.def.mesh) return;
  const auto first = static_cast<std::int64_t>(out.points.size());
  for (const Vec3& v : mesh.def.mesh->vertices()) out.points.push_back(mesh.toWorld(v));
  for (const auto& t : mesh.def.mesh->triangles()) {
    out.polys.push_back({first + t[0], first + t[1], first + t[2]});
    out.wall.push_back(index);
  }
}

}  // namespace graintwin::sim
