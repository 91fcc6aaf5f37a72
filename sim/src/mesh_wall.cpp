#include "graintwin/sim/mesh_wall.h"

#include <algorithm>

namespace graintwin::sim {

MeshWallState makeMeshWallState(const MeshWallDef& def) {
  MeshWallState s;
  s.def = def;
  s.grid = std::make_shared<const MeshGrid>(*def.mesh);
  s.translation = def.translation;
  s.orientation = def.orientation.normalized();
  for (const Vec3& v : def.mesh->vertices()) s.reach = std::max(s.reach, norm(v));
  return s;
}

double advanceMeshWall(MeshWallState& m, double t, double dt) {
  const MotionSegmentDef* seg = activeSegment(m.def.motion, t + 0.5 * dt);
  if (!seg) {
    m.velocity = {};
    m.angular_velocity = {};
    return 0;
  }
  m.velocity = seg->velocity;
  m.angular_velocity = seg->angular_velocity;
  const Vec3 pivot = seg->pivot + m.moved;
  // Bound on the surface's motion: the origin's speed plus rotation times the reach.
  const double speed = norm(m.velocity + cross(m.angular_velocity, m.translation - pivot)) +
                       norm(m.angular_velocity) * m.reach;
  const Vec3 rotation = m.angular_velocity * dt;
  const Vec3 shift = m.velocity * dt;
  const double angle = norm(rotation);
  if (angle > 0) m.orientation = (Quaternion::fromAxisAngle(rotation / angle, angle) * m.orientation).normalized();
  m.translation = pivot + rotateVector(m.translation - pivot, rotation) + shift;
  m.moved += shift;
  m.pivot = seg->pivot + m.moved;  // where the contact law at t + dt needs it
  return speed * dt;
}

}  // namespace graintwin::sim
