// Checkpoints: the complete evolving state of a Simulation in one binary file, written
// atomically, so that a run resumed from one ends bit-identical to an uninterrupted run (with
// the same thread count... and in fact with any: the engine is thread-count independent).
//
// Layout: magic "GTCHKPT\0", format version (uint32), fingerprint string, then sections of
// length-prefixed arrays, then the run state (run_driver.h: the phase list, the current phase
// and its start, the rig's own state; length-prefixed bytes), then an FNV-1a 64 checksum of
// everything before it.
#pragma once

#include <cstdint>
#include <string>

namespace graintwin::sim {

// 2: wall motions, pending pour sizes; 3: body-frame momenta; 4: no stored body inertia;
// 5: the bodies' vectors and rotations column by column; 6: the run state (phase, rig state);
// 7: capillary bridges on mesh walls, removed walls and meshes, deleted particle counts.
inline constexpr std::uint32_t kCheckpointVersion = 7;
// Version 6 files still load (they hold none of version 7's additions: none had happened).
inline constexpr std::uint32_t kOldestReadableCheckpointVersion = 6;

}  // namespace graintwin::sim
