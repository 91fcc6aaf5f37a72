// Checkpoints: the complete evolving state of a Simulation in one binary file, written
// atomically, so that a run resumed from one ends bit-identical to an uninterrupted run (with
// the same thread count... and in fact with any: the engine is thread-count independent).
//
// Layout: magic "GTCHKPT\0", format version (uint32), fingerprint string, then sections of
// length-prefixed arrays, then an FNV-1a 64 checksum of everything before it.
#pragma once

#include <cstdint>
#include <string>

namespace graintwin::sim {

// 2: wall motions, pending pour sizes; 3: body-frame momenta; 4: no stored body inertia;
// 5: the bodies' vectors and rotations column by column
inline constexpr std::uint32_t kCheckpointVersion = 5;

}  // namespace graintwin::sim
