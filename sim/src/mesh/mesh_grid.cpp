#include "graintwin/sim/mesh/mesh_grid.h"

#include <algorithm>
#include <cmath>

#include "graintwin/core/error.h"

namespace graintwin::sim {

namespace {

double axisOf(const Vec3& v, int axis) {
  return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

// The median of the triangles' largest bounding-box extents: a typical triangle size that a few
// large triangles (a disk's fan) do not inflate.
double typicalExtent(const std::vector<Aabb>& boxes) {
  if (boxes.empty()) return 0.0;
  std::vector<double> extents;
  extents.reserve(boxes.size());
  for (const Aabb& b : boxes) {
    const Vec3 e = b.hi - b.lo;
    extents.push_back(std::max({e.x, e.y, e.z}));
  }
  std::nth_element(extents.begin(), extents.begin() + extents.size() / 2, extents.end());
  return extents[extents.size() / 2];
}

// Squared distance from x to the box (0 inside).
double distance2(const Aabb& b, const Vec3& x) {
  double s = 0;
  for (int a = 0; a < 3; ++a) {
    const double v = axisOf(x, a);
    const double d = std::max({axisOf(b.lo, a) - v, 0.0, v - axisOf(b.hi, a)});
    s += d * d;
  }
  return s;
}

}  // namespace

MeshGrid::MeshGrid(const TriangleMesh& mesh, double cell_size) {
  const auto n = static_cast<std::int32_t>(mesh.triangleCount());
  boxes_.resize(std::size_t(n));
  for (std::int32_t t = 0; t < n; ++t) boxes_[t] = mesh.triangleBounds(t);
  const Aabb& b = mesh.bounds();
  const Vec3 extent = b.hi - b.lo;
  const double diagonal = norm(extent);
  cell_ = cell_size > 0 ? cell_size : typicalExtent(boxes_);
  cell_ = std::max(cell_, 1e-9 * diagonal);
  if (!(cell_ > 0)) cell_ = 1;  // empty mesh or a single point
  const double max_cells = std::max(double(1 << 20), 8.0 * n);
  for (;;) {
    for (int a = 0; a < 3; ++a) dims_[a] = std::int64_t(std::floor(axisOf(extent, a) / cell_)) + 1;
    const double cells = double(dims_[0]) * double(dims_[1]) * double(dims_[2]);
    if (cells <= max_cells) break;
    cell_ *= std::max(1.01, std::cbrt(cells / max_cells));
  }
  // Centre the grid on the box.
  origin_ = b.lo - Vec3{double(dims_[0]) * cell_ - extent.x, double(dims_[1]) * cell_ - extent.y,
                        double(dims_[2]) * cell_ - extent.z} *
                       0.5;
  // Counting sort of (cell, triangle): each cell lists its triangles in increasing order.
  start_.assign(std::size_t(dims_[0] * dims_[1] * dims_[2] + 1), 0);
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
      index_.resize(std::size_t(start_.back()));
    }
    std::vector<std::int64_t> fill;
    if (pass == 1) fill.assign(start_.begin(), start_.end() - 1);
    for (std::int32_t t = 0; t < n; ++t) {
      std::int64_t lo[3], hi[3];
      for (int a = 0; a < 3; ++a)
        GT_ASSERT(cellRange(axisOf(boxes_[t].lo, a), axisOf(boxes_[t].hi, a), a, lo[a], hi[a]));
      for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
        for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
          for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
            const std::int64_t c = cellIndex(i, j, k);
            if (pass == 0)
              ++start_[std::size_t(c + 1)];
            else
              index_[std::size_t(fill[std::size_t(c)]++)] = t;
          }
    }
  }
}

bool MeshGrid::cellRange(double a, double b, int axis, std::int64_t& lo, std::int64_t& hi) const {
  const double o = axisOf(origin_, axis);
  const double fa = std::floor((a - o) / cell_), fb = std::floor((b - o) / cell_);
  const auto n = dims_[std::size_t(axis)];
  if (!(fb >= 0) || !(fa < double(n))) return false;  // also false for NaN
  lo = std::int64_t(std::max(fa, 0.0));
  hi = std::int64_t(std::min(fb, double(n - 1)));
  return true;
}

void MeshGrid::candidates(const Vec3& x, double reach, std::vector<std::int32_t>& out) const {
  out.clear();
  if (start_.empty()) return;
  std::int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
    if (!cellRange(axisOf(x, a) - reach, axisOf(x, a) + reach, a, lo[a], hi[a])) return;
  const double reach2 = reach * reach;
  for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
        const std::int64_t c = cellIndex(i, j, k);
        for (std::int64_t p = start_[std::size_t(c)]; p < start_[std::size_t(c + 1)]; ++p) {
          const std::int32_t t = index_[std::size_t(p)];
          if (distance2(boxes_[std::size_t(t)], x) <= reach2) out.push_back(t);
        }
      }
  if (out.size() > 1) {
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
}

}  // namespace graintwin::sim
