// Clumped-sphere (multi-sphere) rigid particles: shapes, their mass properties, and the
// rotation integrator for a full inertia tensor.
#pragma once

#include <string>
#include <vector>

#include "graintwin/core/vec3.h"
#include "graintwin/sim/quaternion.h"

namespace graintwin::sim {

struct ClumpMemberDef {
  Vec3 center;        // m, in the shape's own frame (before scaling)
  double radius = 0;  // m, > 0 (before scaling)
};

struct ClumpShapeDef {
  std::string name;                    // referenced by fills
  std::vector<ClumpMemberDef> members;  // at least one sphere
  double scale = 1;                    // -, applied to centres and radii, > 0
};

// Mass properties of a shape at unit density (multiply by the density), in a principal frame.
struct ClumpShapeProperties {
  double volume = 0;                    // m^3, of the UNION of the member spheres
  // Ascending; the two across a line of member centres are equal, and all three for one centre.
  Vec3 principal_inertia;               // m^5, I / density about the centre of mass
  Quaternion principal_axes;            // maps principal-frame vectors to the shape frame
  Vec3 center_of_mass;                  // m, in the shape frame
  std::vector<Vec3> member_offsets;     // m, member centres in the principal frame, from the COM
  std::vector<double> member_radii;     // m
  double bounding_radius = 0;           // m, max |offset| + radius
  double equivalent_radius = 0;         // m, radius of the sphere of the same volume
};

// What makes `shape` unusable, or "" when it is fine: a centre or radius that is not finite,
// or a sphere (not inside another) whose diameter is below 1/40 of the shape's extent (the
// grid of computeShapeProperties cannot resolve it, and its volume can come out as 0: mixed
// units, mm and m, do that).
std::string shapeProblem(const ClumpShapeDef& shape);

// Integrates the union of the (scaled) member spheres on a grid of `resolution` cells along
// the longest side of the bounding box (points counted once however many spheres hold them),
// then diagonalises the inertia tensor.
ClumpShapeProperties computeShapeProperties(const ClumpShapeDef& shape, int resolution = 160);

// The same shape scaled by `factor`: volume * f^3, inertia * f^5, offsets and radii * f.
ClumpShapeProperties scaled(const ClumpShapeProperties& p, double factor);

// Torque-free rotation over `dt` [s] of a rigid body with principal moments `inertia`
// [kg m^2] (ascending, as computeShapeProperties gives them; in another order the step is still
// second order, but exact for a symmetric top only if the middle one is of the equal pair),
// orientation `q` and space-frame angular momentum `L` [kg m^2/s] (constant). A splitting into
// exact rotations (after Dullweber, Leimkuhler and McLachlan 1997, with the symmetric top's
// exact flow split off, as Fasso 2003 compares): the rotation about L at the rate |L| / I_2,
// then rotations about the principal axes 1, 3, 1 at the rates l_k (1/I_k - 1/I_2). Second
// order and time reversible, keeps |q| = 1, conserves L exactly and the energy to O(dt^2)
// without drift, and is exact for a body with two or three equal moments (the rates about
// their axes vanish).
void freeRotation(Quaternion& q, const Vec3& L, const Vec3& inertia, double dt);

// Space-frame angular velocity [rad/s] for angular momentum L.
inline Vec3 angularVelocity(const Quaternion& q, const Vec3& L, const Vec3& inertia) {
  const Vec3 lb = q.rotateInverse(L);
  return q.rotate({lb.x / inertia.x, lb.y / inertia.y, lb.z / inertia.z});
}

}  // namespace graintwin::sim
