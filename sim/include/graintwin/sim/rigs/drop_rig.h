// The drop test (shared/reference/rigs.md): one particle or clump of the material dropped in a
// fixed orientation onto a flat plate; restitution = rebound speed / impact speed of the centre
// of mass. Read from TOML (datasets/rigs/drop-test.toml, keys in docs/rigs.md); lengths in mm in
// the file, SI here. Frame: the plate is the plane z = 0, gravity along -z.
//
// The CoR search (cor_search.h) finds the input restitution of the plate's interaction that
// reproduces `target_restitution` (the mean over the orientations).
#pragma once

#include <string>
#include <vector>

#include "graintwin/core/config.h"
#include "graintwin/sim/quaternion.h"
#include "graintwin/sim/rigs/rig_setup.h"
#include "graintwin/sim/rigs/single_particle.h"

namespace graintwin::sim::rigs {

// Which of the material's interactions a plate or plane uses: a plate of the particle
// material (particle_particle) or of the boundary material (particle_boundary).
enum class SurfaceKind { particle, boundary };

struct DropRigDef {
  std::string name;    // the rig's name, for outputs
  std::string source;  // the file it was read from
  ParticlePickDef particle;
  std::vector<Quaternion> orientations;  // particle frame -> world at release, >= 1
  double height = 0.1;                   // m, lowest point above the plate at release (> 0)
  double start_gap = 1e-3;  // m, simulated fall: from this gap above the plate at the speed of
                            //   the fall from `height` (free fall is exact), <= height
  SurfaceKind plate = SurfaceKind::particle;
  bool vertical = false;  // restitution from the vertical components (-v_z' / v_z, what a rebound
                          //   height gives) instead of the speeds |v'| / |v| (observables.md)
  double rebound_time_limit = 0.5;  // s after the first contact: the impact must end by then
  RigRunDef run;
  // CoR search (cor_search.h).
  double target_restitution = 0;    // -, measured CoR to reproduce; 0: no search configured
  double search_low = 0.05;         // -, bracket of the input CoR, 0 < low < high <= 1
  double search_high = 1.0;         // -
  double search_tolerance = 0.002;  // -, |measured - target| that ends the search
  int search_max_evaluations = 40;  // -, bracket evaluations included
};

// Reads a rig file's root table (`[rig] type = "drop"`); errors name the file, line and key.
DropRigDef readDropRig(const ConfigTable& root);

}  // namespace graintwin::sim::rigs
