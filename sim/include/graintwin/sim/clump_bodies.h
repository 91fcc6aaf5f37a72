// Rigid clump bodies, structure of arrays (the vectors and rotations too, one array per component:
// column_array.h). Their member spheres live in ParticleArrays (so contacts need no special case),
// marked with their body index; the bodies carry the mass, inertia and motion, and move the
// members rigidly.
#pragma once

#include <cstdint>
#include <vector>

#include "graintwin/core/vec3.h"
#include "graintwin/sim/column_array.h"
#include "graintwin/sim/quaternion.h"
#include "graintwin/sim/rotation_matrix.h"

namespace graintwin::sim {

struct ClumpBodies {
  ColumnArray<Vec3> position;  // m, centre of mass
  // `velocity` and `omega` are the full step's between steps; between a step's drift and its
  // kick (and after a blow-up thrown by the drift) they hold the predicted full-step values the
  // members take in the contact law.
  ColumnArray<Vec3> velocity;           // m/s, at the full step
  ColumnArray<Vec3> velocity_half;      // m/s
  ColumnArray<Quaternion> orientation;  // principal frame -> space frame
  // The angular momenta are kept in the principal (body) frame, where the free rotation turns
  // them and the inertia is diagonal: a step then rotates vectors between frames four times
  // instead of a dozen.
  ColumnArray<Vec3> angular_momentum;       // kg m^2/s, body frame, at the full step
  ColumnArray<Vec3> angular_momentum_half;  // kg m^2/s, body frame at the step's new orientation
  ColumnArray<Vec3> omega;                  // rad/s, space frame, at the full step
  ColumnArray<Vec3> force;                  // N, sum over the members (and gravity)
  ColumnArray<Vec3> torque;                 // N m, about the centre of mass, space frame
  ColumnArray<Vec3> torque_body;            // N m, `torque` in the body frame
  std::vector<double> spin_resistance;      // N m, EDEM rolling magnitude opposing the spin
  ColumnArray<RotationMatrix> rotation;     // -, of `orientation` (built once per step)
  ColumnArray<Vec3> inv_inertia;            // 1/(kg m^2), inverse principal moments
  std::vector<double> mass;                 // kg
  std::vector<double> inv_mass;             // 1/kg
  std::vector<std::int32_t> shape;          // index into the simulation's shapes
  std::vector<std::int64_t> id;             // stable body id
  // Members as particle indices, rows by body (rebuilt whenever particles are reordered).
  std::vector<std::int32_t> member_offsets;
  std::vector<std::int32_t> members;
  // Copies of the members' particle data in row order, rebuilt with the rows (and not saved: a
  // checkpoint load recomputes them), so that moving the members reads in sequence what it would
  // otherwise read at their scattered indices.
  std::vector<Vec3> member_arm;        // m, the member's body_offset (principal frame)
  std::vector<Vec3> member_reference;  // m, the member's reference_position (last list build)

  size_t size() const { return position.size(); }
};

}  // namespace graintwin::sim
