#include "graintwin/sim/neighbor_list.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace graintwin::sim {

namespace {

struct Grid {
  Vec3 origin;
  double cell = 1;
  int nx = 1, ny = 1, nz = 1;

  int coord(double v, double o, int n) const {
    return std::clamp(static_cast<int>((v - o) / cell), 0, n - 1);
  }
  int index(int ix, int iy, int iz) const { return (iz * ny + iy) * nx + ix; }
  int cellOf(const Vec3& p) const {
    return index(coord(p.x, origin.x, nx), coord(p.y, origin.y, ny), coord(p.z, origin.z, nz));
  }
  size_t cells() const { return static_cast<size_t>(nx) * ny * nz; }
};

// A grid over the particles' bounding box with cells no smaller than `min_cell`, coarsened
// when the box would need more than ~4 cells per particle.
// Particles i with (*removed)[i] set are left out.
Grid makeGrid(const ParticleArrays& p, double min_cell, const std::vector<std::uint8_t>* removed) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (size_t i = 0; i < p.size(); ++i) {
    if (removed && (*removed)[i]) continue;
    const Vec3& x = p.position[i];
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  if (lo.x > hi.x) lo = hi = Vec3{};  // no particles (all deleted)
  Grid g;
  g.origin = lo;
  g.cell = min_cell;
  const double budget = 4.0 * std::max<size_t>(p.size(), 1) + 64;
  for (;;) {
    g.nx = std::max(1, static_cast<int>((hi.x - lo.x) / g.cell) + 1);
    g.ny = std::max(1, static_cast<int>((hi.y - lo.y) / g.cell) + 1);
    g.nz = std::max(1, static_cast<int>((hi.z - lo.z) / g.cell) + 1);
    if (static_cast<double>(g.nx) * g.ny * g.nz <= budget) break;
    g.cell *= 1.25;
  }
  return g;
}

// Particles per chunk of the build's loops.
constexpr std::int32_t kBuildChunk = 256;

// Slot of pair (a, b), a < b, in the old list, or -1.
std::int32_t findSlot(const std::vector<std::int32_t>& offsets, const std::vector<std::int32_t>& neighbor,
                      std::int32_t a, std::int32_t b) {
  for (std::int32_t s = offsets[a]; s < offsets[a + 1]; ++s)
    if (neighbor[s] == b) return s;
  return -1;
}

}  // namespace

void NeighborList::build(ParticleArrays& p, const std::vector<WallState>& walls, double skin,
                         const HistoryLayout& layout, int threads,
                         const std::vector<std::uint8_t>* removed) {
  const bool rolling_history = layout.rolling;
  const auto n_before = static_cast<std::int32_t>(p.size());
  auto kept = [&](std::int32_t i) { return !removed || !(*removed)[i]; };
  double max_radius = 0;
  for (std::int32_t i = 0; i < n_before; ++i)
    if (kept(i)) max_radius = std::max(max_radius, p.radius[i]);
  const Grid grid = makeGrid(p, 2 * max_radius + skin, removed);

  // Counting sort of the kept particles by cell (stable in index).
  cell_of_.resize(n_before);
  cell_start_.assign(grid.cells() + 1, 0);
  for (std::int32_t i = 0; i < n_before; ++i) {
    cell_of_[i] = grid.cellOf(p.position[i]);
    if (kept(i)) ++cell_start_[cell_of_[i] + 1];
  }
  std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  order_.resize(cell_start_.back());
  {
    std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::int32_t i = 0; i < n_before; ++i)
      if (kept(i)) order_[fill[cell_of_[i]]++] = i;
  }
  const auto n = static_cast<std::int32_t>(order_.size());

  // Old lists, indexed by old particle index, for carrying history.
  std::vector<std::int32_t> old_offsets = std::move(offsets), old_neighbor = std::move(neighbor);
  std::vector<Vec3> old_shear = std::move(shear), old_rolling = std::move(rolling);
  std::vector<std::uint8_t> old_bridge = std::move(bridge), old_wall_bridge = std::move(wall_bridge);
  std::vector<std::int32_t> old_wall_offsets = std::move(wall_offsets),
                            old_wall_index = std::move(wall_index);
  std::vector<Vec3> old_wall_shear = std::move(wall_shear), old_wall_rolling = std::move(wall_rolling);
  // Particles appended since the last build (insertion) have no old index and no history.
  const auto n_old = static_cast<std::int32_t>(old_offsets.empty() ? 0 : old_offsets.size() - 1);
  const bool have_old = n_old > 0;

  // Particles reordered by cell: new index k holds old particle old_of[k], and the members of
  // cell c are the contiguous indices cell_start_[c] .. cell_start_[c + 1].
  std::vector<std::int32_t> old_of = order_;
  p.permute(order_, threads);

  // Candidates j > i of particle i within the cutoff. A particle's index follows its cell's, so
  // j > i holds for all of a cell after i's (in linear index) and for the later members of its
  // own: only the rest of its own cell and the 13 forward neighbour cells are visited, half the
  // distance checks of the full 27-cell stencil.
  auto forEachCandidate = [&](std::int32_t i, auto&& visit) {
    const Vec3& xi = p.position[i];
    const int cx = grid.coord(xi.x, grid.origin.x, grid.nx);
    const int cy = grid.coord(xi.y, grid.origin.y, grid.ny);
    const int cz = grid.coord(xi.z, grid.origin.z, grid.nz);
    const bool frozen_i = p.inv_mass[i] == 0;
    const std::int32_t body_i = p.body[i];
    const double ri = p.radius[i];
    auto scan = [&](std::int32_t first, std::int32_t last) {
      for (std::int32_t j = first; j < last; ++j) {
        if (frozen_i && p.inv_mass[j] == 0) continue;
        if (body_i >= 0 && p.body[j] == body_i) continue;  // members of one clump
        const double cut = ri + p.radius[j] + skin;
        if (norm2(p.position[j] - xi) < cut * cut) visit(j);
      }
    };
    const int own = grid.index(cx, cy, cz);
    for (int dz = 0; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z >= grid.nz) continue;
      for (int dy = dz == 0 ? 0 : -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= grid.ny) continue;
        for (int dx = dz == 0 && dy == 0 ? 0 : -1; dx <= 1; ++dx) {
          const int x = cx + dx;
          if (x < 0 || x >= grid.nx) continue;
          const int c = grid.index(x, y, z);
          scan(c == own ? i + 1 : cell_start_[c], cell_start_[c + 1]);
        }
      }
    }
  };

  // One search: the particles in chunks, handed out dynamically (a hopper's pile and fill cost
  // many times its falling stream per particle), each chunk keeping the sorted rows of its
  // particles (each row sorted so the order never depends on the cell layout); once the offsets
  // are known, the chunks' rows are copied into place and the history carried.
  offsets.assign(n + 1, 0);
  const std::int32_t chunks = (n + kBuildChunk - 1) / kBuildChunk;
  if (chunk_rows_.size() < static_cast<size_t>(chunks)) chunk_rows_.resize(chunks);
#pragma omp parallel num_threads(threads) if (n >= 512)
  {
#pragma omp for schedule(dynamic)
    for (std::int32_t c = 0; c < chunks; ++c) {
      std::vector<std::int32_t>& rows = chunk_rows_[c];
      rows.clear();
      for (std::int32_t i = c * kBuildChunk, end = std::min(n, i + kBuildChunk); i < end; ++i) {
        const size_t first = rows.size();
        forEachCandidate(i, [&](std::int32_t j) { rows.push_back(j); });
        std::sort(rows.begin() + static_cast<std::ptrdiff_t>(first), rows.end());
        offsets[i + 1] = static_cast<std::int32_t>(rows.size() - first);
      }
    }
#pragma omp single
    {
      std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
      const size_t slots = offsets[n];
      neighbor.resize(slots);
      shear.assign(slots, Vec3{});
      rolling.assign(rolling_history ? slots : 0, Vec3{});
      // Every pair pass writes each slot's reaction before the gather reads it: no zeroing.
      reaction_force.resize(slots);
      reaction_torque.resize(slots);
      reaction_spin_resistance.resize(layout.spin_resistance ? slots : 0);
      bridge.assign(layout.bridges ? slots : 0, 0);
    }
#pragma omp for schedule(dynamic)
    for (std::int32_t c = 0; c < chunks; ++c) {
      const std::int32_t first = c * kBuildChunk, last = std::min(n, first + kBuildChunk);
      std::copy(chunk_rows_[c].begin(), chunk_rows_[c].end(), neighbor.begin() + offsets[first]);
      if (!have_old) continue;
      for (std::int32_t i = first; i < last; ++i)
        for (std::int32_t t = offsets[i]; t < offsets[i + 1]; ++t) {
          const std::int32_t oi = old_of[i], oj = old_of[neighbor[t]];
          if (oi >= n_old || oj >= n_old) continue;
          const std::int32_t a = std::min(oi, oj), b = std::max(oi, oj);
          const std::int32_t old = findSlot(old_offsets, old_neighbor, a, b);
          if (old < 0) continue;
          const double sign = oi < oj ? 1.0 : -1.0;  // history kept from the first particle's side
          shear[t] = old_shear[old] * sign;
          if (rolling_history && !old_rolling.empty()) rolling[t] = old_rolling[old] * sign;
          if (layout.bridges && !old_bridge.empty()) bridge[t] = old_bridge[old];
        }
    }
  }
  const size_t slots = offsets[n];

  // Reverse rows: slots where j is second, ascending.
  reverse_offsets.assign(n + 1, 0);
  for (size_t s = 0; s < slots; ++s) ++reverse_offsets[neighbor[s] + 1];
  std::partial_sum(reverse_offsets.begin(), reverse_offsets.end(), reverse_offsets.begin());
  reverse_slots.resize(slots);
  {
    std::vector<std::int32_t> fill(reverse_offsets.begin(), reverse_offsets.end() - 1);
    for (size_t s = 0; s < slots; ++s) reverse_slots[fill[neighbor[s]]++] = static_cast<std::int32_t>(s);
  }

  // Wall candidates per particle, in wall order: found per chunk (the chunks' pair rows are
  // copied by now: their buffers take the wall indices), then copied into place with history.
  const auto nw = static_cast<std::int32_t>(walls.size());
  wall_offsets.assign(n + 1, 0);
#pragma omp parallel for num_threads(threads) schedule(dynamic) if (n >= 512)
  for (std::int32_t c = 0; c < chunks; ++c) {
    std::vector<std::int32_t>& found = chunk_rows_[c];
    found.clear();
    for (std::int32_t i = c * kBuildChunk, end = std::min(n, i + kBuildChunk); i < end; ++i) {
      if (p.inv_mass[i] == 0) continue;
      const size_t first = found.size();
      Vec3 nrm;
      double d;
      for (std::int32_t w = 0; w < nw; ++w)
        if (!walls[w].removed &&
            wallDistance(walls[w].def, p.position[i], p.radius[i] + skin, nrm, d))
          found.push_back(w);
      wall_offsets[i + 1] = static_cast<std::int32_t>(found.size() - first);
    }
  }
  std::partial_sum(wall_offsets.begin(), wall_offsets.end(), wall_offsets.begin());
  const size_t wslots = wall_offsets[n];
  wall_index.resize(wslots);
  wall_shear.assign(wslots, Vec3{});
  wall_rolling.assign(rolling_history ? wslots : 0, Vec3{});
  wall_force.assign(wslots, Vec3{});
  wall_torque.assign(wslots, Vec3{});
  wall_bridge.assign(layout.bridges ? wslots : 0, 0);
  const auto n_old_walls =
      static_cast<std::int32_t>(old_wall_offsets.empty() ? 0 : old_wall_offsets.size() - 1);
#pragma omp parallel for num_threads(threads) schedule(dynamic) if (n >= 512)
  for (std::int32_t c = 0; c < chunks; ++c) {
    const std::int32_t first = c * kBuildChunk, last = std::min(n, first + kBuildChunk);
    std::copy(chunk_rows_[c].begin(), chunk_rows_[c].end(),
              wall_index.begin() + wall_offsets[first]);
    for (std::int32_t i = first; i < last; ++i) {
      const std::int32_t oi = old_of[i];
      if (oi >= n_old_walls) continue;
      for (std::int32_t s = wall_offsets[i]; s < wall_offsets[i + 1]; ++s)
        for (std::int32_t t = old_wall_offsets[oi]; t < old_wall_offsets[oi + 1]; ++t) {
          if (old_wall_index[t] != wall_index[s]) continue;
          wall_shear[s] = old_wall_shear[t];
          if (rolling_history && !old_wall_rolling.empty()) wall_rolling[s] = old_wall_rolling[t];
          if (layout.bridges && !old_wall_bridge.empty()) wall_bridge[s] = old_wall_bridge[t];
        }
    }
  }

  for (std::int32_t i = 0; i < n; ++i) p.reference_position[i] = p.position[i];
  last_old_of_ = std::move(old_of);
  ++builds;
}

void NeighborList::buildMeshRows(const ParticleArrays& p, const std::vector<MeshWallState>& meshes,
                                 double reach, const HistoryLayout& layout) {
  constexpr int K = kMeshContactSlots;
  const auto n = static_cast<std::int32_t>(p.size());
  std::vector<std::int32_t> old_offsets = std::move(mesh_row_offsets), old_mesh = std::move(mesh_row_mesh);
  std::vector<Vec3> old_shear = std::move(mesh_shear), old_rolling = std::move(mesh_rolling),
                    old_normal = std::move(mesh_normal);
  std::vector<std::uint8_t> old_active = std::move(mesh_active),
                            old_bridge = std::move(mesh_bridge);
  const auto n_old = static_cast<std::int32_t>(old_offsets.empty() ? 0 : old_offsets.size() - 1);

  mesh_row_offsets.assign(n + 1, 0);
  mesh_row_mesh.clear();
  mesh_cand_offsets.assign(1, 0);
  mesh_candidates.clear();
  std::vector<std::int32_t> found;
  for (std::int32_t i = 0; i < n; ++i) {
    if (p.inv_mass[i] > 0) {
      for (size_t m = 0; m < meshes.size(); ++m) {
        if (meshes[m].removed) continue;
        meshes[m].grid->candidates(meshes[m].toMesh(p.position[i]), p.radius[i] + reach, found);
        if (found.empty()) continue;
        mesh_row_mesh.push_back(static_cast<std::int32_t>(m));
        mesh_candidates.insert(mesh_candidates.end(), found.begin(), found.end());
        mesh_cand_offsets.push_back(static_cast<std::int32_t>(mesh_candidates.size()));
      }
    }
    mesh_row_offsets[i + 1] = static_cast<std::int32_t>(mesh_row_mesh.size());
  }
  const size_t rows = mesh_row_mesh.size();
  mesh_shear.assign(rows * K, Vec3{});
  mesh_rolling.assign(layout.rolling ? rows * K : 0, Vec3{});
  mesh_normal.assign(rows * K, Vec3{});
  mesh_active.assign(rows * K, 0);
  mesh_bridge.assign(layout.bridges ? rows * K : 0, 0);
  mesh_force.assign(rows, Vec3{});
  mesh_torque.assign(rows, Vec3{});
  if (n_old == 0) return;
  for (std::int32_t i = 0; i < n; ++i) {
    const std::int32_t oi = i < static_cast<std::int32_t>(last_old_of_.size()) ? last_old_of_[i] : i;
    if (oi >= n_old) continue;
    for (std::int32_t r = mesh_row_offsets[i]; r < mesh_row_offsets[i + 1]; ++r)
      for (std::int32_t q = old_offsets[oi]; q < old_offsets[oi + 1]; ++q) {
        if (old_mesh[q] != mesh_row_mesh[r]) continue;
        for (int k = 0; k < K; ++k) {
          mesh_shear[r * K + k] = old_shear[q * K + k];
          mesh_normal[r * K + k] = old_normal[q * K + k];
          mesh_active[r * K + k] = old_active[q * K + k];
          if (layout.bridges && !old_bridge.empty()) mesh_bridge[r * K + k] = old_bridge[q * K + k];
          if (layout.rolling && !old_rolling.empty()) mesh_rolling[r * K + k] = old_rolling[q * K + k];
        }
      }
  }
}

size_t NeighborList::bytes() const {
  auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return b(offsets) + b(neighbor) + b(shear) + b(rolling) + b(reaction_force) + b(reaction_torque) +
         b(reaction_spin_resistance) + b(reverse_offsets) + b(reverse_slots) + b(wall_offsets) +
         b(wall_index) + b(wall_shear) + b(wall_rolling) + b(bridge) + b(wall_bridge) +
         b(wall_force) + b(wall_torque) + b(mesh_row_offsets) + b(mesh_row_mesh) +
         b(mesh_cand_offsets) + b(mesh_candidates) + b(mesh_shear) + b(mesh_rolling) +
         b(mesh_normal) + b(mesh_active) + b(mesh_bridge) + b(mesh_force) + b(mesh_torque) +
         b(cell_of_) + b(cell_start_) + b(order_) +
         std::accumulate(chunk_rows_.begin(), chunk_rows_.end(), size_t{0},
                         [&](size_t sum, const auto& rows) { return sum + b(rows); });
}

}  // namespace graintwin::sim
