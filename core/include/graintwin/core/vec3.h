// A plain 3-vector of doubles for definitions, geometry and per-contact arithmetic.
// Particle state itself is stored as structure-of-arrays (see sim/particles.h).
#pragma once

#include <cmath>

namespace graintwin {

struct Vec3 {
  double x = 0, y = 0, z = 0;

  constexpr Vec3() = default;
  constexpr Vec3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}

  constexpr Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3 operator-() const { return {-x, -y, -z}; }
  constexpr Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3 operator/(double s) const { return {x / s, y / s, z / s}; }
  constexpr Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  constexpr Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  constexpr Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
  constexpr bool operator==(const Vec3&) const = default;
};

constexpr Vec3 operator*(double s, const Vec3& v) { return v * s; }
constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// to = v, one component at a time, for results stored in hot loops. A Vec3 assigned whole can be
// copied through the stack as 8-byte stores that a 16-byte load then reads back, which the store
// buffer cannot forward: a stall of a dozen cycles per store (a tenth of the pair pass once).
[[gnu::always_inline]] inline void storeComponents(Vec3& to, const Vec3& v) {
  to.x = v.x;
  to.y = v.y;
  to.z = v.z;
}

inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
constexpr double norm2(const Vec3& a) { return dot(a, a); }
// a / |a|, or zero when |a| is zero.
inline Vec3 normalizedOrZero(const Vec3& a) {
  const double n = norm(a);
  return n > 0 ? a / n : Vec3{};
}

}  // namespace graintwin
