// Welding coincident points with a hash grid of cell size = tolerance: a point's match, if
// any, lies in its own cell or one of the 26 around it.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

#include "graintwin/sim/mesh/triangle_mesh.h"

namespace graintwin::sim {

namespace {

struct CellKey {
  std::int64_t i, j, k;
  bool operator==(const CellKey&) const = default;
};

struct CellHash {
  std::size_t operator()(const CellKey& c) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t v : {c.i, c.j, c.k})
      h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

CellKey cellOf(const Vec3& p, double inv_cell) {
  return {std::int64_t(std::floor(p.x * inv_cell)), std::int64_t(std::floor(p.y * inv_cell)),
          std::int64_t(std::floor(p.z * inv_cell))};
}

}  // namespace

std::vector<std::int32_t> weldPoints(const std::vector<Vec3>& points, double tolerance,
                                     std::vector<Vec3>& welded) {
  welded.clear();
  std::vector<std::int32_t> id(points.size());
  if (!(tolerance > 0)) {
    // Exact matches only.
    std::unordered_map<CellKey, std::int32_t, CellHash> exact;
    for (std::size_t p = 0; p < points.size(); ++p) {
      const Vec3& x = points[p];
      const double coords[3] = {x.x + 0.0, x.y + 0.0, x.z + 0.0};  // -0 and +0 alike
      CellKey key;
      std::memcpy(&key.i, &coords[0], 8);
      std::memcpy(&key.j, &coords[1], 8);
      std::memcpy(&key.k, &coords[2], 8);
      const auto [it, added] = exact.try_emplace(key, std::int32_t(welded.size()));
      if (added) welded.push_back(x);
      id[p] = it->second;
    }
    return id;
  }
  const double inv_cell = 1.0 / tolerance;
  const double tol2 = tolerance * tolerance;
  std::unordered_map<CellKey, std::vector<std::int32_t>, CellHash> grid;
  grid.reserve(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    const Vec3& x = points[p];
    const CellKey c = cellOf(x, inv_cell);
    std::int32_t match = -1;
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj)
        for (std::int64_t dk = -1; dk <= 1; ++dk) {
          const auto it = grid.find({c.i + di, c.j + dj, c.k + dk});
          if (it == grid.end()) continue;
          for (std::int32_t v : it->second)
            if (norm2(welded[v] - x) <= tol2 && (match < 0 || v < match)) match = v;
        }
    if (match < 0) {
      match = std::int32_t(welded.size());
      welded.push_back(x);
      grid[c].push_back(match);
    }
    id[p] = match;
  }
  return id;
}

}  // namespace graintwin::sim
