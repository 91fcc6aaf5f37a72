// A uniform grid over a mesh's bounding box, each cell listing the triangles whose bounding
// boxes overlap it (mesh frame), to find the triangles that may lie within reach of a point.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "graintwin/sim/mesh/triangle_mesh.h"

namespace graintwin::sim {

class MeshGrid {
 public:
  MeshGrid() = default;
  // `cell_size` [m] <= 0: the median largest extent of the triangles' bounding boxes. The cell
  // size grows if needed to keep the grid within max(2^20, 8 x triangles) cells.
  explicit MeshGrid(const TriangleMesh& mesh, double cell_size = 0);

  // Triangles that may lie within `reach` [m] of `x` (mesh frame): every triangle whose
  // distance to x is below reach is listed (and others whose bounding box is that close).
  // `out` is cleared first and comes back sorted, without repeats.
  void candidates(const Vec3& x, double reach, std::vector<std::int32_t>& out) const;

  double cellSize() const { return cell_; }                          // m
  const std::array<std::int64_t, 3>& dims() const { return dims_; }  // cells along x, y, z

 private:
  std::int64_t cellIndex(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return (k * dims_[1] + j) * dims_[0] + i;
  }
  // Cell range [lo, hi] covering [a, b] along `axis`, clamped; false when it misses the grid.
  bool cellRange(double a, double b, int axis, std::int64_t& lo, std::int64_t& hi) const;

  Vec3 origin_;      // m, low corner of cell (0, 0, 0)
  double cell_ = 0;  // m, cell edge
  std::array<std::int64_t, 3> dims_{0, 0, 0};
  std::vector<std::int64_t> start_;  // CSR: cell c's triangles at index_[start_[c] .. [c+1])
  std::vector<std::int32_t> index_;
  std::vector<Aabb> boxes_;  // m, per-triangle bounding boxes
};

}  // namespace graintwin::sim
