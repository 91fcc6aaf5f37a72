// One particle of a material for the single-particle rigs (drop test, inclined plane): a sphere
// or one of the material's clump shapes, of a given volume-equivalent size, placed against a
// plane in a given orientation, and its centre-of-mass motion read back.
#pragma once

#include <string>

#include "graintwin/core/error.h"
#include "graintwin/sim/rigs/material_set.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim::rigs {

struct ParticlePickDef {
  std::string shape = "sphere";  // "sphere" or the name of a clump shape of the material
  double radius = 0;             // m, volume-equivalent radius; 0: the material's mean radius
  bool lock_rotation = false;    // spheres only: never rotates (rolling blocked)
  InputLocation shape_at;        // where `shape` was given, for errors found with the material
};

// Reads `[particle]`: `shape`, `diameter_mm` (volume-equivalent; absent: the material's mean
// size after its size_scale) and, when `rotation_lock_key`, `lock_rotation` (default
// `lock_default`).
ParticlePickDef readParticlePick(const ConfigTable& t, bool rotation_lock_key, bool lock_default);

// The clump shape index of `pick` in `m.defined_shapes`, or -1 for a sphere; an InputError at
// pick.shape_at when the material has no such shape.
int pickedShape(const ParticlePickDef& pick, const MaterialSet& m);

// The particle's volume-equivalent radius [m] (the material's mean radius when 0).
double pickedRadius(const ParticlePickDef& pick, const MaterialSet& m);

// Member offsets from the centre of mass [m] and radii [m] of the particle in orientation `q`
// (its own frame -> world): one member at 0 for a sphere.
struct ParticleGeometry {
  std::vector<Vec3> offset;    // m, world frame
  std::vector<double> radius;  // m
  double mass = 0;             // kg
  double bounding_radius = 0;  // m, max |offset| + radius
};
ParticleGeometry particleGeometry(const ParticlePickDef& pick, const MaterialSet& m,
                                  const Quaternion& q);

// Adds the particle to `sim` (which must hold m.defined_shapes in order and no other particle:
// singleParticleShapes) with orientation `q`, its centre of mass on the line through `point` along
// `normal` (unit) such that its extreme point along -normal lies `gap` [m] above the plane
// through `point`, moving at `velocity` [m/s]. Calls particlesChanged().
void placeParticle(Simulation& sim, const ParticlePickDef& pick, const MaterialSet& m,
                   const Quaternion& q, const Vec3& point, const Vec3& normal, double gap,
                   const Vec3& velocity);

// Sets def.shapes to the material's defined shapes (for placeParticle).
void singleParticleShapes(SimulationDef& def, const MaterialSet& m);

// Centre-of-mass position [m] and velocity [m/s] of the one particle in `sim`.
Vec3 particlePosition(const Simulation& sim);
Vec3 particleVelocity(const Simulation& sim);
// Angular velocity [rad/s].
Vec3 particleOmega(const Simulation& sim);

// Whether any sphere of `sim` overlaps the plane through `point` with unit `normal`.
bool touchesPlane(const Simulation& sim, const Vec3& point, const Vec3& normal);

}  // namespace graintwin::sim::rigs
