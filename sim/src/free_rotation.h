// Private to sim: the inline kernel of the clump rotation integrator (clump.h freeRotation),
// shared by clump.cpp and the body drift in clump_dynamics.cpp.
#pragma once

#include <cmath>

#include "graintwin/core/vec3.h"
#include "graintwin/sim/quaternion.h"

namespace graintwin::sim {

// sin and cos of x; DEM steps turn a body by 1e-7 to 1e-3 rad, where a Taylor series is exact
// to double precision and several times cheaper than std::sin and std::cos: below 2e-4 the
// first omitted terms (x^5/120, x^4/24) are under half an ulp, below 1e-2 those of x^9, x^8.
[[gnu::always_inline]] inline void smallAngleSinCos(double x, double& s, double& c) {
  const double x2 = x * x;
  if (std::abs(x) < 2e-4) {
    s = x - x * x2 * (1.0 / 6);
    c = 1 - 0.5 * x2;
  } else if (std::abs(x) < 1e-2) {
    s = x * (1 - x2 / 6 * (1 - x2 / 20 * (1 - x2 / 42)));
    c = 1 - x2 / 2 * (1 - x2 / 12 * (1 - x2 / 30));
  } else {
    s = std::sin(x);
    c = std::cos(x);
  }
}

// Exact rotation of the body about its principal axis A (0, 1, 2) for `dt`: q <- q r with r the
// rotation by phi = dt l_A / I_A; the body-frame momentum l turns the other way, by r^-1. The
// half-angle (for r) and the angle (for l) are both taken from phi, not one from the other, so
// that the five sub-rotations of a step form a short chain of dependent operations.
template <int A>
[[gnu::always_inline]] inline void rotateAbout(Quaternion& q, double (&l)[3],
                                               const double (&inv_inertia)[3], double dt) {
  constexpr int U = (A + 1) % 3, V = (A + 2) % 3;  // the plane normal to the axis, cyclic order
  const double phi = dt * l[A] * inv_inertia[A];
  double s, c, sin_phi, cos_phi;
  smallAngleSinCos(0.5 * phi, s, c);
  smallAngleSinCos(phi, sin_phi, cos_phi);
  // q * r with r = (c, s e_A): the product written out for one non-zero imaginary part.
  const double v[3] = {q.x, q.y, q.z};
  const double w = q.w;
  double out[3];
  out[A] = v[A] * c + w * s;
  out[U] = v[U] * c + v[V] * s;
  out[V] = v[V] * c - v[U] * s;
  q = {w * c - v[A] * s, out[0], out[1], out[2]};
  const double lu = l[U], lv = l[V];
  l[U] = cos_phi * lu + sin_phi * lv;
  l[V] = cos_phi * lv - sin_phi * lu;
}

// The torque-free rotation of clump.h's freeRotation with the angular momentum given in the body
// frame, `lb` = q^-1 L [kg m^2/s], which it keeps up to date as the frame turns (L itself is
// constant in space): each sub-rotation turns two components of `lb` instead of rotating L
// afresh. Inline, so that a body's state stays in registers through the step.
[[gnu::always_inline]] inline void freeRotationBodyFrame(Quaternion& q, Vec3& lb,
                                                         const Vec3& inertia, double dt) {
  double l[3] = {lb.x, lb.y, lb.z};
  const double inv[3] = {1 / inertia.x, 1 / inertia.y, 1 / inertia.z};
  rotateAbout<2>(q, l, inv, 0.5 * dt);
  rotateAbout<1>(q, l, inv, 0.5 * dt);
  rotateAbout<0>(q, l, inv, dt);
  rotateAbout<1>(q, l, inv, 0.5 * dt);
  rotateAbout<2>(q, l, inv, 0.5 * dt);
  q = q.normalized();  // each factor is a unit quaternion: renormalise once against rounding
  lb = {l[0], l[1], l[2]};
}

}  // namespace graintwin::sim
