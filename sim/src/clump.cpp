#include "graintwin/sim/clump.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "body_lanes.h"
#include "graintwin/core/error.h"

namespace graintwin::sim {

namespace {

// How the member centres lie: all at one point, on one line, or neither. The union of spheres
// centred on one line is symmetric about it, so its centre of mass lies on the line and its two
// moments about axes across the line are equal (all three, and the centre of mass at the point,
// when the centres coincide). The grid's cells are not symmetric about the line: they leave the
// centre of mass ~1e-5 of the size off it, the moments ~1e-4 apart and the axial eigenvector
// tilted, so for such shapes these come from the symmetry instead.
enum class CenterLayout { point, line, general };

// Finds the layout; for a point or a line, `origin` is on it and `direction` along the line.
CenterLayout centerLayout(const std::vector<Vec3>& centers, Vec3& origin, Vec3& direction) {
  origin = centers.front();
  Vec3 far = origin;
  double reach = 0;  // m, the largest coordinate: the centres' rounding is ~1e-16 of it
  for (const Vec3& c : centers) {
    if (norm2(c - origin) > norm2(far - origin)) far = c;
    reach = std::max({reach, std::abs(c.x), std::abs(c.y), std::abs(c.z)});
  }
  const double span = norm(far - origin);
  const double rounding = 1e-15 * reach;
  if (span <= rounding) return CenterLayout::point;
  direction = (far - origin) / span;
  for (const Vec3& c : centers)
    if (norm(cross(c - origin, direction)) > 1e-9 * span + rounding) return CenterLayout::general;
  return CenterLayout::line;
}

// The principal frame of a shape with its centres on a line along `direction` (or at a point):
// the axial moment d^T I d and the two across it, (trace - axial) / 2, in ascending order (the
// axial one first unless the grid's noise puts it above the others), columns right-handed.
void symmetricFrame(CenterLayout layout, const Vec3& direction, const Eigen::Matrix3d& inertia,
                    Eigen::Matrix3d& axes, Eigen::Vector3d& moments) {
  if (layout == CenterLayout::point) {  // a sphere's three moments
    axes.setIdentity();
    moments.setConstant(inertia.trace() / 3);
    return;
  }
  const Eigen::Vector3d axis(direction.x, direction.y, direction.z);
  Eigen::Index least = 0;  // any unit vector across the line, from the axis least aligned with it
  axis.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d across1 = axis.cross(Eigen::Vector3d::Unit(least)).normalized();
  const Eigen::Vector3d across2 = axis.cross(across1);  // (axis, across1, across2) right-handed
  const double axial = axis.dot(inertia * axis);
  const double across = 0.5 * (inertia.trace() - axial);
  if (axial <= across) {
    axes << axis, across1, across2;
    moments << axial, across, across;
  } else {
    axes << across1, across2, axis;
    moments << across, across, axial;
  }
}

}  // namespace

std::string shapeProblem(const ClumpShapeDef& shape) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (size_t m = 0; m < shape.members.size(); ++m) {
    const Vec3 c = shape.members[m].center;
    const double r = shape.members[m].radius;
    if (!std::isfinite(c.x + c.y + c.z) || !std::isfinite(r) || !(r > 0))
      return "sphere[" + std::to_string(m) +
             "]: the centre and radius must be finite, the radius > 0";
    lo = {std::min(lo.x, c.x - r), std::min(lo.y, c.y - r), std::min(lo.z, c.z - r)};
    hi = {std::max(hi.x, c.x + r), std::max(hi.y, c.y + r), std::max(hi.z, c.z + r)};
  }
  const Vec3 extent = hi - lo;
  const double size = std::max({extent.x, extent.y, extent.z});
  for (size_t m = 0; m < shape.members.size(); ++m) {
    const ClumpMemberDef& a = shape.members[m];
    bool covered = false;  // inside a larger member (or an equal one listed before it)
    for (size_t k = 0; k < shape.members.size() && !covered; ++k) {
      const ClumpMemberDef& b = shape.members[k];
      covered = k != m && (b.radius > a.radius || (b.radius == a.radius && k < m)) &&
                norm(a.center - b.center) + a.radius <= b.radius;
    }
    if (covered || 2 * a.radius * 40 >= size) continue;
    std::ostringstream s;
    s << "sphere[" << m << "] (radius " << a.radius << ") is too small for the shape's extent of "
      << size << " (its diameter must be at least 1/40 of it, or it must lie inside another "
      << "sphere): the spheres are far apart relative to their radii, so the shape's volume and "
      << "inertia cannot be computed; are center_m and radius_m in the same units (metres)?";
    return s.str();
  }
  return "";
}

ClumpShapeProperties computeShapeProperties(const ClumpShapeDef& shape, int resolution) {
  GT_ASSERT(!shape.members.empty() && shape.scale > 0 && resolution > 0);
  std::vector<Vec3> c;
  std::vector<double> r;
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const auto& m : shape.members) {
    c.push_back(m.center * shape.scale);
    r.push_back(m.radius * shape.scale);
    lo = {std::min(lo.x, c.back().x - r.back()), std::min(lo.y, c.back().y - r.back()),
          std::min(lo.z, c.back().z - r.back())};
    hi = {std::max(hi.x, c.back().x + r.back()), std::max(hi.y, c.back().y + r.back()),
          std::max(hi.z, c.back().z + r.back())};
  }
  const Vec3 extent = hi - lo;
  const double h = std::max({extent.x, extent.y, extent.z}) / resolution;
  const int nx = static_cast<int>(std::ceil(extent.x / h)),
            ny = static_cast<int>(std::ceil(extent.y / h)),
            nz = static_cast<int>(std::ceil(extent.z / h));
  // First and second moments of the union by the midpoint rule on cell centres.
  double volume = 0;
  Vec3 first;
  double sxx = 0, syy = 0, szz = 0, sxy = 0, sxz = 0, syz = 0;
  const double dv = h * h * h;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec3 p = lo + Vec3{(i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h};
        bool inside = false;
        for (size_t m = 0; m < c.size() && !inside; ++m) inside = norm2(p - c[m]) <= r[m] * r[m];
        if (!inside) continue;
        volume += dv;
        first += p * dv;
        sxx += p.x * p.x * dv;
        syy += p.y * p.y * dv;
        szz += p.z * p.z * dv;
        sxy += p.x * p.y * dv;
        sxz += p.x * p.z * dv;
        syz += p.y * p.z * dv;
      }
  GT_ASSERT(volume > 0);  // shapeProblem refuses the shapes the grid cannot resolve
  ClumpShapeProperties out;
  out.volume = volume;
  // Second moments about the grid's centroid, then the inertia tensor (unit density).
  const Vec3 g0 = first / volume;
  const double cxx = sxx - volume * g0.x * g0.x, cyy = syy - volume * g0.y * g0.y,
               czz = szz - volume * g0.z * g0.z;
  const double cxy = sxy - volume * g0.x * g0.y, cxz = sxz - volume * g0.x * g0.z,
               cyz = syz - volume * g0.y * g0.z;
  // A line's (or a point's) centre of mass is on it; the moments about it differ from those
  // about the centroid by V (g0 - g)(g0 - g)^T, second order in the grid's ~1e-5 offset.
  Vec3 line_origin, line_direction;
  const CenterLayout layout = centerLayout(c, line_origin, line_direction);
  Vec3 g = g0;
  if (layout == CenterLayout::point) g = line_origin;
  if (layout == CenterLayout::line)
    g = line_origin + dot(g0 - line_origin, line_direction) * line_direction;
  out.center_of_mass = g;
  Eigen::Matrix3d inertia;
  inertia << cyy + czz, -cxy, -cxz, -cxy, cxx + czz, -cyz, -cxz, -cyz, cxx + cyy;
  Eigen::Matrix3d axes;  // columns: principal axes in the shape frame
  Eigen::Vector3d moments;
  if (layout == CenterLayout::general) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);  // ascending
    axes = eig.eigenvectors();
    moments = eig.eigenvalues();
  } else {
    symmetricFrame(layout, line_direction, inertia, axes, moments);
  }
  if (axes.determinant() < 0) axes.col(2) *= -1;  // a proper rotation
  const Eigen::Quaterniond q(axes);
  out.principal_axes = Quaternion{q.w(), q.x(), q.y(), q.z()}.normalized();
  out.principal_inertia = {moments(0), moments(1), moments(2)};
  for (size_t m = 0; m < c.size(); ++m) {
    out.member_offsets.push_back(out.principal_axes.rotateInverse(c[m] - g));
    out.member_radii.push_back(r[m]);
    out.bounding_radius = std::max(out.bounding_radius, norm(c[m] - g) + r[m]);
  }
  out.equivalent_radius = std::cbrt(3.0 * volume / (4.0 * M_PI));
  return out;
}

ClumpShapeProperties scaled(const ClumpShapeProperties& p, double f) {
  ClumpShapeProperties out = p;
  out.volume *= f * f * f;
  out.principal_inertia *= f * f * f * f * f;
  out.center_of_mass *= f;
  for (auto& o : out.member_offsets) o *= f;
  for (auto& r : out.member_radii) r *= f;
  out.bounding_radius *= f;
  out.equivalent_radius *= f;
  return out;
}

void freeRotation(Quaternion& q, const Vec3& L, const Vec3& inertia, double dt) {
  const Vec3 l = q.rotateInverse(L);
  body_lanes::Quat<double> qb{q.w, q.x, q.y, q.z};
  body_lanes::V3<double> lb{l.x, l.y, l.z};
  body_lanes::freeRotationBodyFrame(qb, lb, {1 / inertia.x, 1 / inertia.y, 1 / inertia.z}, dt);
  q = body_lanes::lane(qb, 0);
}

}  // namespace graintwin::sim
