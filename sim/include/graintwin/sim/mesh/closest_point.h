// The point of a triangle closest to a point, and which feature it lies on, by the Voronoi
// region test of Ericson, Real-Time Collision Detection (2005), section 5.1.5. Points on a
// region's boundary go to the lower-dimensional feature (an edge or a vertex).
#pragma once

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

enum class FeatureKind : int { face = 0, edge = 1, vertex = 2 };

struct TriangleClosest {
  Vec3 point;                            // m, closest point of the triangle
  FeatureKind kind = FeatureKind::face;  // interior, edge or corner
  // Local feature: edge k joins corners k and (k + 1) % 3; vertex k is corner k. 0 for a face.
  int local = 0;
};

// Closest point of triangle (a, b, c) to p.
inline TriangleClosest closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                              const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {a, FeatureKind::vertex, 0};
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {b, FeatureKind::vertex, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {a + ab * (d1 / (d1 - d3)), FeatureKind::edge, 0};
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {c, FeatureKind::vertex, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {a + ac * (d2 / (d2 - d6)), FeatureKind::edge, 2};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + (c - b) * w, FeatureKind::edge, 1};
  }
  const double inv = 1.0 / (va + vb + vc);
  return {a + ab * (vb * inv) + ac * (vc * inv), FeatureKind::face, 0};
}

}  // namespace graintwin::sim
