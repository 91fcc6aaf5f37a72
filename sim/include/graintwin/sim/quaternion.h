// Unit quaternions for rigid-body orientation: q maps body-frame vectors to the space frame.
#pragma once

#include <cmath>

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

struct Quaternion {
  double w = 1, x = 0, y = 0, z = 0;  // -, w + xi + yj + zk, kept at unit length

  Quaternion operator*(const Quaternion& b) const {
    return {w * b.w - x * b.x - y * b.y - z * b.z, w * b.x + x * b.w + y * b.z - z * b.y,
            w * b.y - x * b.z + y * b.w + z * b.x, w * b.z + x * b.y - y * b.x + z * b.w};
  }
  Quaternion conjugate() const { return {w, -x, -y, -z}; }
  Quaternion normalized() const {
    const double inv = 1 / std::sqrt(w * w + x * x + y * y + z * z);
    return {w * inv, x * inv, y * inv, z * inv};
  }
  // Rotates a body-frame vector into the space frame.
  Vec3 rotate(const Vec3& v) const {
    const Vec3 u{x, y, z};
    const Vec3 t = 2.0 * cross(u, v);
    return v + w * t + cross(u, t);
  }
  // Rotates a space-frame vector into the body frame.
  Vec3 rotateInverse(const Vec3& v) const { return conjugate().rotate(v); }

  // Rotation by `angle` [rad] about the unit `axis`.
  static Quaternion fromAxisAngle(const Vec3& axis, double angle) {
    const double s = std::sin(0.5 * angle);
    return {std::cos(0.5 * angle), axis.x * s, axis.y * s, axis.z * s};
  }
};

}  // namespace graintwin::sim
