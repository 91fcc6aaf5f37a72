// Private to sim: the obstacles of insertion (pouring.cpp, pack_insertion.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

// Spheres (existing particles and those just placed) near the insertion region, hashed on a
// uniform grid for overlap tests.
class ObstacleGrid {
 public:
  explicit ObstacleGrid(double cell) : cell_(cell) {}
  void add(const Vec3& x, double r) {
    const auto k = static_cast<std::int32_t>(centres_.size());
    centres_.push_back(x);
    radii_.push_back(r);
    cells_[key(x)].push_back(k);
    max_radius_ = std::max(max_radius_, r);
  }
  // Whether a sphere of radius r at x overlaps one of the spheres.
  bool overlaps(const Vec3& x, double r) const { return within(x, r); }
  // Whether x is closer than r_k + extra to the centre of some sphere k (extra [m] may be
  // negative: spheres with r_k + extra <= 0 count for nothing).
  bool within(const Vec3& x, double extra) const {
    const int reach = static_cast<int>(std::ceil(std::max(0.0, extra + max_radius_) / cell_));
    const long cx = coord(x.x), cy = coord(x.y), cz = coord(x.z);
    for (long dz = -reach; dz <= reach; ++dz)
      for (long dy = -reach; dy <= reach; ++dy)
        for (long dx = -reach; dx <= reach; ++dx) {
          const auto it = cells_.find(pack(cx + dx, cy + dy, cz + dz));
          if (it == cells_.end()) continue;
          for (std::int32_t k : it->second) {
            const double gap = extra + radii_[k];
            if (gap > 0 && norm2(x - centres_[k]) < gap * gap) return true;
          }
        }
    return false;
  }

 private:
  long coord(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static std::int64_t pack(long x, long y, long z) {
    return ((x & 0x1fffff) << 42) | ((y & 0x1fffff) << 21) | (z & 0x1fffff);
  }
  std::int64_t key(const Vec3& x) const { return pack(coord(x.x), coord(x.y), coord(x.z)); }

  double cell_;
  double max_radius_ = 0;
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
  std::unordered_map<std::int64_t, std::vector<std::int32_t>> cells_;
};

}  // namespace graintwin::sim
