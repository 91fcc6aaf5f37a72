#include <algorithm>
#include <cmath>

#include "graintwin/sim/wall.h"

namespace graintwin::sim {

namespace {

// Unit vector perpendicular to `a` (any), for degenerate radial directions.
Vec3 anyPerpendicular(const Vec3& a) {
  const Vec3 t = std::abs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  return normalizedOrZero(cross(a, t));
}

// Thin two-sided ring between inner and outer radius (a disk when inner = 0).
bool annulusDistance(const WallDef& w, const Vec3& x, double reach, Vec3& n, double& dist) {
  const Vec3 rel = x - w.point;
  const double h = dot(rel, w.normal);
  if (std::abs(h) >= reach) return false;
  const Vec3 radial = rel - h * w.normal;
  const double rr = norm(radial);
  const double clamped = std::clamp(rr, w.inner_radius, w.radius);
  if (rr - clamped >= reach || clamped - rr >= reach) return false;
  const Vec3 u = rr > 0 ? radial / rr : anyPerpendicular(w.normal);
  const Vec3 d = h * w.normal + (rr - clamped) * u;
  dist = norm(d);
  if (dist >= reach) return false;
  n = dist > 0 ? d / dist : (h >= 0 ? w.normal : -w.normal);
  return true;
}

bool cylinderDistance(const WallDef& w, const Vec3& x, double reach, Vec3& n, double& dist) {
  const Vec3 rel = x - w.point;
  const double h = dot(rel, w.normal);
  if (h <= -reach || h >= w.length + reach) return false;
  const Vec3 radial = rel - h * w.normal;
  const double rr = norm(radial);
  const Vec3 u = rr > 0 ? radial / rr : anyPerpendicular(w.normal);
  if (h >= 0 && h <= w.length) {
    // Facing the lateral surface: signed distance on the particles' side.
    dist = w.inside ? w.radius - rr : rr - w.radius;
    n = w.inside ? -u : u;
    return dist < reach && dist > -reach;
  }
  // Beyond an end: the nearest point is on the rim circle.
  const double hc = std::clamp(h, 0.0, w.length);
  const Vec3 d = (h - hc) * w.normal + (rr - w.radius) * u;
  dist = norm(d);
  if (dist >= reach || dist == 0) return false;
  n = d / dist;
  return true;
}

}  // namespace

bool wallDistance(const WallDef& w, const Vec3& x, double reach, Vec3& n, double& dist) {
  switch (w.type) {
    case WallType::plane: {
      // One-sided: particles live on the +normal side.
      dist = dot(x - w.point, w.normal);
      n = w.normal;
      return dist < reach && dist > -reach;
    }
    case WallType::disk:
    case WallType::annulus: return annulusDistance(w, x, reach, n, dist);
    case WallType::cylinder: return cylinderDistance(w, x, reach, n, dist);
  }
  return false;
}

std::int64_t removalStep(double remove_at, double dt) {
  return std::llround(remove_at / dt);
}

const MotionSegmentDef* activeSegment(const std::vector<MotionSegmentDef>& motion, double t) {
  for (const auto& s : motion)
    if (t >= s.start && t < s.end) return &s;
  return nullptr;
}

Vec3 rotateVector(const Vec3& v, const Vec3& rotation) {
  const double angle = norm(rotation);
  if (angle == 0) return v;
  const Vec3 k = rotation / angle;
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + cross(k, v) * s + k * (dot(k, v) * (1 - c));
}

double advanceWall(WallState& w, double t, double dt, double reach) {
  const MotionSegmentDef* seg = activeSegment(w.def, t + 0.5 * dt);
  if (!seg) {
    w.velocity = {};
    w.angular_velocity = {};
    return 0;
  }
  w.velocity = seg->velocity;
  w.angular_velocity = seg->angular_velocity;
  w.pivot = seg->pivot + w.translation;
  // How far the surface can move: the velocity of its reference point, plus, for rotation not
  // about its own axis of symmetry, the tilt times the reach.
  const Vec3 axis = w.def.normal;
  const Vec3 v_point = w.velocity + cross(w.angular_velocity, w.def.point - w.pivot);
  const Vec3 w_perp = w.angular_velocity - dot(w.angular_velocity, axis) * axis;
  double surface_speed;
  if (w.def.type == WallType::plane) {
    surface_speed = std::abs(dot(v_point, axis)) + norm(w_perp) * reach;
  } else {
    const double extent = std::hypot(w.def.radius, w.def.length);
    surface_speed = norm(v_point) + norm(w_perp) * extent;
  }
  // Rigid motion over the step: rotate about the pivot, then translate.
  const Vec3 rotation = w.angular_velocity * dt;
  const Vec3 shift = w.velocity * dt;
  w.def.point = w.pivot + rotateVector(w.def.point - w.pivot, rotation) + shift;
  w.def.normal = normalizedOrZero(rotateVector(w.def.normal, rotation));
  w.translation += shift;
  // The pivot at the end of the step, where the contact law (evaluated at t + dt) needs it for
  // the wall's velocity at a contact point.
  w.pivot = seg->pivot + w.translation;
  return surface_speed * dt;
}

}  // namespace graintwin::sim
