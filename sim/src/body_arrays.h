// Private to sim/: the one list of the clump bodies' per-body arrays. The checkpoint saves and
// loads them through it, its consistency check measures them through it, and the body sort
// permutes them through it, so an array added to ClumpBodies and to this list is handled by all
// three (and one missing from it is caught by the checkpoint round-trip test).
#pragma once

#include "graintwin/sim/clump_bodies.h"

namespace graintwin::sim {

// Calls io.vec(array) for every array with one entry per body (not the member rows).
template <class IO, class Bodies>
void forEachBodyArray(IO& io, Bodies& b) {
  // clang-format off
  io.vec(b.position); io.vec(b.velocity); io.vec(b.velocity_half); io.vec(b.orientation);
  io.vec(b.angular_momentum); io.vec(b.angular_momentum_half); io.vec(b.omega); io.vec(b.force);
  io.vec(b.torque); io.vec(b.torque_body); io.vec(b.spin_resistance); io.vec(b.rotation);
  io.vec(b.inv_inertia); io.vec(b.mass); io.vec(b.inv_mass); io.vec(b.shape); io.vec(b.id);
  // clang-format on
}

}  // namespace graintwin::sim
