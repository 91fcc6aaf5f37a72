#include "settle_bed.h"

#include <cmath>
#include <iostream>

namespace graintwin::bench {

using namespace sim;

SimulationDef settleBedDef(size_t particles, double side) {
  SimulationDef d;
  d.dt = 1e-5;
  d.end_time = 1.5;
  d.gravity = {0, 0, -9.81};
  const double radius = 2.5e-3;
  // Lattice pitch 1.02 d: layers of (side / pitch)^2 spheres.
  const double pitch = 1.02 * 2 * radius;
  const double per_layer = std::floor(side / pitch) * std::floor(side / pitch);
  const double height = std::ceil(particles / per_layer) * pitch + pitch;
  d.domain_min = {-0.01, -0.01, -0.01};
  d.domain_max = {side + 0.01, side + 0.01, height + 0.05};
  d.materials.push_back({"grain", 1e7, 0.35, 1430});
  d.materials.push_back({"steel", 2e11, 0.3, 7800});
  d.interactions.push_back({"grain", "grain", 0.6, 0.1, 0.55, 0.3});
  d.interactions.push_back({"grain", "steel", 0.6, 0.1, 0.55, 0.3});
  d.rolling_model = RollingModelKind::edem;
  LatticeFillDef fill;
  fill.material = "grain";
  fill.count = particles;
  fill.size.kind = SizeDistributionDef::Kind::constant;
  fill.size.radius = radius;
  fill.region_min = {0, 0, 0};
  fill.region_max = {side, side, height};
  fill.spacing_factor = 1.02;
  fill.velocity_jitter = 0.05;
  d.fills.push_back(fill);
  auto plane = [&](const char* name, Vec3 point, Vec3 normal) {
    WallDef w;
    w.name = name;
    w.material = "steel";
    w.type = WallType::plane;
    w.point = point;
    w.normal = normal;
    d.walls.push_back(w);
  };
  plane("floor", {0, 0, 0}, {0, 0, 1});
  plane("x_min", {0, 0, 0}, {1, 0, 0});
  plane("x_max", {side, 0, 0}, {-1, 0, 0});
  plane("y_min", {0, 0, 0}, {0, 1, 0});
  plane("y_max", {0, side, 0}, {0, -1, 0});
  return d;
}

void settle(Simulation& s, bool verbose) {
  const size_t n = s.particles().size();
  const double mass = s.particles().mass.empty() ? 1 : s.particles().mass[0];
  // Rest: mean kinetic energy of a sphere moving at 1 mm/s.
  const double rest = 0.5 * mass * 1e-6 * n;
  while (s.time() < s.def().end_time) {
    s.run(s.time() + 0.05);
    const double ke = s.kineticEnergy();
    if (verbose)
      std::cerr << "settling: t = " << s.time() << " s, kinetic energy " << ke << " J, contacts "
                << s.contactCount() << "\n";
    if (s.time() > 0.2 && ke < rest) break;
  }
}

}  // namespace graintwin::bench
