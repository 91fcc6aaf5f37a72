// VTK XML PolyData (.vtp) files that ParaView opens, and .pvd collections that give them
// their times. Arrays are inline base64 binary (format="binary", UInt64 headers), so every file
// stays well-formed XML. Every file is written atomically.
//
//   OUTDIR/vtk/particles_<step>.vtp  points = centres [m]; point data radius [m], velocity
//                                    [m/s], angular_velocity [rad/s], id, material
//   OUTDIR/vtk/walls_<step>.vtp      wall surfaces as polygons; cell data wall (index)
//   OUTDIR/vtk/particles.pvd, walls.pvd   the collections, with each file's time [s]
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "graintwin/sim/output/wall_mesh.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

// The text of a .vtp file holding the snapshot's particles as points with vertex cells.
std::string particlesVtp(const Snapshot& snapshot);
// The text of a .vtp file holding `mesh` as polygons; `names` (per wall index) go in a comment.
std::string wallsVtp(const PolyMesh& mesh, const std::vector<std::string>& names);

struct PvdEntry {
  double time = 0;   // s
  std::string file;  // relative to the .pvd file
};
// The text of a .pvd collection.
std::string pvdCollection(const std::vector<PvdEntry>& entries);

// Base64 (RFC 4648, with padding) of `bytes` bytes at `data`.
std::string base64(const void* data, size_t bytes);

// Writes a time series of particle and wall files into one directory.
class VtkSeriesWriter {
 public:
  // Creates `directory` if needed.
  explicit VtkSeriesWriter(std::string directory);
  // Writes particles_<step>.vtp and walls_<step>.vtp and rewrites both collections. Walls and
  // mesh walls are drawn in their current pose (cell data "wall": walls first, then meshes, the
  // order of Simulation::wallForces()); planes are clipped to the box [lo, hi] [m].
  void write(const Snapshot& snapshot, std::int64_t step, const std::vector<WallState>& walls,
             const std::vector<MeshWallState>& meshes, const Vec3& lo, const Vec3& hi);
  // Resuming: lists the files an earlier run wrote for the snapshot at `step` (time [s]) in both
  // collections (without writing the files; writeCollections() then rewrites the collections);
  // false (nothing listed) when its particle file is missing.
  bool adopt(double time, std::int64_t step);
  void writeCollections() const;
  const std::string& directory() const { return directory_; }

 private:
  std::string directory_;
  std::vector<PvdEntry> particles_, walls_;
};

}  // namespace graintwin::sim
