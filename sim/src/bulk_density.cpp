#include "graintwin/sim/bulk_density.h"

#include <cmath>
#include <map>
#include <numbers>

#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

namespace {

bool inRegion(const ContainerRegion& c, const Vec3& x) {
  if (c.cylinder) return std::hypot(x.x - c.base_center.x, x.y - c.base_center.y) < c.radius && x.z > c.base_center.z;
  return x.x > c.box_min.x && x.x < c.box_max.x && x.y > c.box_min.y && x.y < c.box_max.y &&
         x.z > c.box_min.z && x.z < c.box_max.z;
}

}  // namespace

BulkDensity measureBulkDensity(const Simulation& sim, const ContainerRegion& c) {
  const ParticleArrays& p = sim.particles();
  BulkDensity out;
  const double base = c.cylinder ? c.base_center.z : c.box_min.z;
  out.area = c.cylinder ? std::numbers::pi * c.radius * c.radius
                        : (c.box_max.x - c.box_min.x) * (c.box_max.y - c.box_min.y);
  double mean_diameter = 0;
  size_t counted = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0 || !inRegion(c, p.position[i])) continue;
    // Members carry an equal share of their clump's mass.
    out.mass += p.mass[i];
    mean_diameter += 2 * p.radius[i];
    ++counted;
  }
  if (counted == 0) return out;
  mean_diameter /= static_cast<double>(counted);
  // Top surface: the highest particle top in each column of about two diameters, averaged.
  const double cell = 2 * mean_diameter;
  std::map<std::pair<long, long>, double> top;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0 || !inRegion(c, p.position[i])) continue;
    const auto key = std::make_pair(static_cast<long>(std::floor(p.position[i].x / cell)),
                                    static_cast<long>(std::floor(p.position[i].y / cell)));
    const double z = p.position[i].z + p.radius[i];
    auto [it, fresh] = top.try_emplace(key, z);
    if (!fresh) it->second = std::max(it->second, z);
  }
  double sum = 0;
  for (const auto& [key, z] : top) sum += z - base;
  out.columns = static_cast<int>(top.size());
  out.fill_height = sum / out.columns;
  out.density = out.mass / (out.area * out.fill_height);
  return out;
}

}  // namespace graintwin::sim
