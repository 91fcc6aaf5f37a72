// Deleting particles that leave the scene: those whose centre leaves the domain (with
// SimulationDef::leaving_domain = delete) or enters a sink region. The run goes on without them;
// what was deleted is counted, per cause, with its mass. A clump goes whole: when one member
// leaves the domain, or its centre of mass enters a sink.
#pragma once

#include <cstdint>
#include <string>

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

// What happens to a particle whose centre leaves the domain.
enum class LeavingDomain {
  stop,    // the run stops with an error naming the particle (a blow-up, by default)
  remove,  // the particle is deleted and counted; the run goes on
};

// A box whose particles are deleted as soon as their centre (a clump's: its centre of mass) is
// inside it: a catch tray below a discharge, a drain.
struct SinkDef {
  std::string name;             // used in outputs
  Vec3 region_min, region_max;  // m, the box (min < max on every axis)
};

// Particles deleted so far for one cause (the domain, or one sink).
struct DeletionCount {
  std::int64_t particles = 0;  // spheres, clump members included
  std::int64_t clumps = 0;     // clump bodies (their members are in `particles`)
  double mass = 0;             // kg, of the particles and clumps deleted
};

}  // namespace graintwin::sim
