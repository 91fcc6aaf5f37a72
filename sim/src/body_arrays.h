// Private to sim/: the one list of the clump bodies' per-body arrays. The checkpoint saves and
// loads them through it, its consistency check measures them through it, and the body sort
// permutes them through it, so an array added to ClumpBodies and to this list is handled by all
// three (and one missing from it is caught by the checkpoint round-trip test).
#pragma once

#include "graintwin/sim/clump_bodies.h"

namespace graintwin::sim {

// Calls io.vec(column) for each column of a ColumnArray.
template <class IO, class Array>
void vecColumns(IO& io, Array& a) {
  for (int c = 0; c < Array::kColumns; ++c) io.vec(a.columnVector(c));
}

// Calls io.vec(array) for every array with one entry per body (not the member rows), column by
// column for the vectors and rotations.
template <class IO, class Bodies>
void forEachBodyArray(IO& io, Bodies& b) {
  // clang-format off
  vecColumns(io, b.position); vecColumns(io, b.velocity); vecColumns(io, b.velocity_half);
  vecColumns(io, b.orientation); vecColumns(io, b.angular_momentum);
  vecColumns(io, b.angular_momentum_half); vecColumns(io, b.omega); vecColumns(io, b.force);
  vecColumns(io, b.torque); vecColumns(io, b.torque_body); io.vec(b.spin_resistance);
  vecColumns(io, b.rotation); vecColumns(io, b.inv_inertia); io.vec(b.mass); io.vec(b.inv_mass);
  io.vec(b.shape); io.vec(b.id);
  // clang-format on
}

}  // namespace graintwin::sim
