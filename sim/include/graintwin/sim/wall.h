// Walls: infinite planes, finite disks and annuli, finite cylinders (inside or outside), each
// moving rigidly with a piecewise time profile. The wall's velocity at the contact point
// enters the contact law; the force and torque that particles exert on each wall are recorded.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

enum class WallType { plane, disk, annulus, cylinder };

// A constant-velocity piece of a wall's motion, active for start <= t < end.
struct MotionSegmentDef {
  double start = 0;            // s
  double end = 0;              // s, > start
  Vec3 velocity;               // m/s, translation
  Vec3 angular_velocity;       // rad/s, rotation about `pivot`
  Vec3 pivot;                  // m, a point on the rotation axis at t = 0 (moves with the wall)
};

struct WallDef {
  std::string name;            // used in outputs ("floor", "platform")
  std::string material;        // name of a MaterialDef
  WallType type = WallType::plane;
  Vec3 point;                  // m: plane point; disk/annulus centre; cylinder base centre
  Vec3 normal{0, 0, 1};        // -, plane/disk/annulus normal or cylinder axis (normalised)
  double radius = 0;           // m, disk radius, annulus outer radius, cylinder radius
  double inner_radius = 0;     // m, annulus inner radius (< radius)
  double length = 0;           // m, cylinder length along `normal` from `point`
  bool inside = true;          // cylinder: particles inside (true) or outside
  std::vector<MotionSegmentDef> motion;  // empty: fixed
  // s, > 0: the wall is taken out of the scene at the step nearest this time (step
  // round(remove_at / dt)): it acts in every force pass before that step's and in none from it
  // on (a tube lifted away at once); 0: never.
  double remove_at = 0;
};

// The step at which a wall or mesh with `remove_at` [s] is removed (remove_at > 0), at time
// step `dt` [s].
std::int64_t removalStep(double remove_at, double dt);

// A wall's current pose and how it moves.
struct WallState {
  WallDef def;          // current geometry (point, normal move with the wall)
  Vec3 translation;     // m, accumulated translation since t = 0
  Vec3 velocity;        // m/s, translation velocity over the current step
  Vec3 angular_velocity;  // rad/s, over the current step
  Vec3 pivot;           // m, current rotation pivot
  bool removed = false;  // taken out of the scene (remove_at reached): no contacts, no motion
};

// Closest-feature query: whether a sphere at `x` with reach `reach` [m] (radius + skin)
// touches the wall; gives the unit normal from wall to sphere and the signed distance [m]
// of the centre from the surface along it.
bool wallDistance(const WallDef& wall, const Vec3& x, double reach, Vec3& normal, double& distance);

// Velocity [m/s] of the wall's surface at point p.
inline Vec3 wallVelocityAt(const WallState& w, const Vec3& p) {
  return w.velocity + cross(w.angular_velocity, p - w.pivot);
}

// The motion segment active at time t, or nullptr.
const MotionSegmentDef* activeSegment(const std::vector<MotionSegmentDef>& motion, double t);
inline const MotionSegmentDef* activeSegment(const WallDef& def, double t) {
  return activeSegment(def.motion, t);
}

// Moves the wall over [t, t + dt] with the segment active at the step's midpoint, and sets its
// velocity for the step. Returns how far its surface moved, as a bound for the neighbour list
// over `reach` [m] (the largest distance of the wall's region from the rotation axis).
double advanceWall(WallState& wall, double t, double dt, double reach);

// Rotates v by the rotation vector `rotation` [rad] (Rodrigues).
Vec3 rotateVector(const Vec3& v, const Vec3& rotation);

}  // namespace graintwin::sim
