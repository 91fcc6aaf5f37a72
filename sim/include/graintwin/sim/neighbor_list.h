// Neighbour search: a cell grid built by counting sort, a half Verlet list with a skin in
// compressed rows (pairs i < j), and the per-contact history stored beside the list and
// carried across rebuilds. Particle-wall candidates are listed per particle the same way.
//
// Forces are made thread-count independent by never accumulating across threads: the pair
// pass stores each pair's reaction on j in its slot, and a gather pass sums, for every
// particle, its own pairs then its reverse slots, always in slot order.
#pragma once

#include <cstdint>
#include <vector>

#include "graintwin/sim/mesh_wall.h"
#include "graintwin/sim/particles.h"
#include "graintwin/sim/wall.h"

namespace graintwin::sim {

// Which per-contact state the contact model keeps (sized only when used).
struct HistoryLayout {
  bool rolling = false;          // EPSD rolling spring per slot
  bool spin_resistance = false;  // EDEM rolling magnitude per slot
  bool bridges = false;          // capillary bridge formed, per slot
};

class NeighborList {
 public:
  // Pair slots, rows by first particle i: slots offsets[i] .. offsets[i+1] hold j > i.
  std::vector<std::int32_t> offsets;
  std::vector<std::int32_t> neighbor;
  std::vector<Vec3> shear;        // m, tangential spring per slot
  std::vector<Vec3> rolling;      // N m, rolling spring per slot (only with rolling history)
  std::vector<Vec3> reaction_force;   // N, force on j from the slot's contact
  std::vector<Vec3> reaction_torque;  // N m, torque on j from the slot's contact
  std::vector<double> reaction_spin_resistance;  // N m, EDEM rolling magnitude on j
  std::vector<std::uint8_t> bridge;   // 1 while a capillary bridge joins the pair
  // Reverse rows: for particle j, the slots in which it is the second particle, ascending.
  std::vector<std::int32_t> reverse_offsets;
  std::vector<std::int32_t> reverse_slots;

  // Wall slots, rows by particle.
  std::vector<std::int32_t> wall_offsets;
  std::vector<std::int32_t> wall_index;
  std::vector<Vec3> wall_shear;    // m
  std::vector<Vec3> wall_rolling;  // N m
  std::vector<Vec3> wall_force;    // N, force on the wall from the slot's contact
  std::vector<Vec3> wall_torque;   // N m, torque on the wall about its reference point
  std::vector<std::uint8_t> wall_bridge;  // 1 while a capillary bridge joins particle and wall

  // Mesh rows: (particle, mesh) pairs within reach, rows by particle. Each row lists its
  // candidate triangles and keeps kMeshContactSlots history slots.
  std::vector<std::int32_t> mesh_row_offsets;   // per particle
  std::vector<std::int32_t> mesh_row_mesh;      // per row: mesh index
  std::vector<std::int32_t> mesh_cand_offsets;  // per row, into mesh_candidates
  std::vector<std::int32_t> mesh_candidates;    // triangle indices
  std::vector<Vec3> mesh_shear;     // m, rows x slots
  std::vector<Vec3> mesh_rolling;   // N m, rows x slots (rolling history only)
  std::vector<Vec3> mesh_normal;    // -, rows x slots: the slot's last contact normal (world)
  std::vector<std::uint8_t> mesh_active;  // rows x slots
  std::vector<std::uint8_t> mesh_bridge;  // rows x slots: 1 while a capillary bridge holds
  std::vector<Vec3> mesh_force;     // N, per row: force on the mesh
  std::vector<Vec3> mesh_torque;    // N m, per row: torque on the mesh about its origin

  int builds = 0;  // number of builds so far

  // Rebuilds the lists for `particles` (reordered by cell, for locality and the half stencil),
  // carrying the history of pairs and wall contacts that persist. Pairs are listed when their
  // surfaces are closer than `reach` [m]: the Verlet skin plus any range of action across a gap.
  // Particles i with (*removed)[i] set are dropped from the arrays (deletion); walls marked
  // removed get no slots.
  void build(ParticleArrays& particles, const std::vector<WallState>& walls, double reach,
             const HistoryLayout& layout, int threads,
             const std::vector<std::uint8_t>* removed = nullptr);

  // Rebuilds the mesh rows after build() (same particle order), carrying their history.
  void buildMeshRows(const ParticleArrays& particles, const std::vector<MeshWallState>& meshes,
                     double reach, const HistoryLayout& layout);

  // The order of the last build: new particle index -> its index before that build.
  const std::vector<std::int32_t>& lastOrder() const { return last_old_of_; }

  size_t pairSlots() const { return neighbor.size(); }
  size_t wallSlots() const { return wall_index.size(); }
  // Bytes held by the lists (for memory figures).
  size_t bytes() const;

 private:
  std::vector<std::int32_t> cell_of_;    // per particle, scratch
  std::vector<std::int32_t> cell_start_;  // per cell + 1, scratch
  std::vector<std::int32_t> order_;      // particles sorted by cell, scratch
  std::vector<std::int32_t> last_old_of_;  // new index -> index before the last build
  std::vector<std::vector<std::int32_t>>
      chunk_rows_;  // per chunk of particles: their rows, scratch
};

}  // namespace graintwin::sim
