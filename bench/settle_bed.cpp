#include "settle_bed.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "bed_csv.h"
#include "graintwin/sim/mesh/mesh_generators.h"

namespace graintwin::bench {

using namespace sim;

namespace {

// The bed cases' start: lattice pitch / diameter, and the uniform random velocity [m/s] per
// component each sphere starts with.
constexpr double kBedLatticeSpacing = 1.2;
constexpr double kBedVelocityJitter = 0.5;

// settle10k's box of side `side` [m] and its material: the scene without its particles, the
// domain reaching `height` [m] (plus 5 cm) above the floor.
SimulationDef bedBoxDef(double side, double height) {
  SimulationDef d;
  d.dt = 1e-5;
  d.end_time = 1.5;
  d.gravity = {0, 0, -9.81};
  d.domain_min = {-0.01, -0.01, -0.01};
  d.domain_max = {side + 0.01, side + 0.01, height + 0.05};
  d.materials.push_back({"grain", 1e7, 0.35, 1430});
  d.materials.push_back({"steel", 2e11, 0.3, 7800});
  d.interactions.push_back({"grain", "grain", 0.6, 0.1, 0.55, 0.3});
  d.interactions.push_back({"grain", "steel", 0.6, 0.1, 0.55, 0.3});
  d.rolling_model = RollingModelKind::edem;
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

}  // namespace

SimulationDef settleBedDef(size_t particles, double side) {
  const double radius = 2.5e-3;
  // A loose lattice, each sphere jittered within its cell: it rains down in no order, so the
  // bed it settles into is random and dense (a lattice at 1.02 d falls in columns and keeps
  // them: coordination 2.7 where a random bed of this friction has ~4).
  const double pitch = kBedLatticeSpacing * 2 * radius;
  const double per_layer = std::floor(side / pitch) * std::floor(side / pitch);
  const double height = std::ceil(particles / per_layer) * pitch + pitch;
  SimulationDef d = bedBoxDef(side, height);
  LatticeFillDef fill;
  fill.material = "grain";
  fill.count = particles;
  fill.size.kind = SizeDistributionDef::Kind::constant;
  fill.size.radius = radius;
  fill.region_min = {0, 0, 0};
  fill.region_max = {side, side, height};
  fill.spacing_factor = kBedLatticeSpacing;
  fill.velocity_jitter = kBedVelocityJitter;
  d.fills.push_back(fill);
  return d;
}

SimulationDef denseBedDef(const std::vector<BedSphere>& bed, double side) {
  double top = 0;
  for (const BedSphere& b : bed) top = std::max(top, b.position.z + b.radius);
  SimulationDef d = bedBoxDef(side, top);
  d.spheres.reserve(bed.size());
  for (const BedSphere& b : bed) {
    SphereDef sphere;
    sphere.material = "grain";
    sphere.position = b.position;
    sphere.radius = b.radius;
    d.spheres.push_back(sphere);
  }
  return d;
}

SimulationDef clumpBedDef(size_t clumps, double side) {
  SimulationDef d = settleBedDef(clumps, side);
  d.shapes = {{"dimer", {{{-1.25e-3, 0, 0}, 2.5e-3}, {{1.25e-3, 0, 0}, 2.5e-3}}, 1.0}};
  LatticeFillDef& fill = d.fills[0];
  fill.shape = "dimer";
  // The size distribution is of the volume-equivalent radius: this dimer at scale 1.
  fill.size.radius = computeShapeProperties(d.shapes[0]).equivalent_radius;
  // The lattice's pitch is that of the dimer's bounding sphere (3.75 mm).
  const double pitch = kBedLatticeSpacing * 2 * 3.75e-3;
  const double per_layer = std::floor(side / pitch) * std::floor(side / pitch);
  fill.region_max.z = std::ceil(clumps / per_layer) * pitch + pitch;
  d.domain_max.z = fill.region_max.z + 0.05;
  return d;
}

SimulationDef singleSphereClumpBedDef(size_t clumps, double side) {
  SimulationDef d = settleBedDef(clumps, side);
  d.shapes = {{"single", {{{0, 0, 0}, 2.5e-3}}, 1.0}};
  d.fills[0].shape = "single";
  return d;
}

SimulationDef drumDef(size_t particles, bool mesh) {
  SimulationDef d;
  d.dt = 1e-5;
  d.end_time = 10;
  d.domain_min = {-0.06, -0.01, -0.06};
  d.domain_max = {0.06, 0.05, 0.06};
  d.materials = {{"grain", 1e7, 0.35, 1430}, {"steel", 2e11, 0.3, 7800}};
  d.interactions = {{"grain", "grain", 0.6, 0.1, 0.55}, {"grain", "steel", 0.6, 0.1, 0.55}};
  const double omega = 30 * 2 * M_PI / 60;  // 30 rpm about +y
  const MotionSegmentDef spin{0, 1e9, {}, {0, omega, 0}, {0, 0, 0}};
  if (mesh) {
    MeshWallDef drum;
    drum.name = "drum";
    drum.material = "steel";
    drum.mesh = std::make_shared<const TriangleMesh>(makeDrumMesh(0.042, 0.040, 64, 13, 2, true));
    drum.orientation = Quaternion::fromAxisAngle({1, 0, 0}, -M_PI / 2);  // mesh z -> world y
    drum.motion = {spin};
    d.meshes = {drum};
  } else {
    WallDef mantle;
    mantle.name = "mantle";
    mantle.material = "steel";
    mantle.type = WallType::cylinder;
    mantle.point = {0, 0, 0};
    mantle.normal = {0, 1, 0};
    mantle.radius = 0.042;
    mantle.length = 0.040;
    mantle.inside = true;
    mantle.motion = {spin};
    WallDef front = mantle, back = mantle;
    front.name = "front";
    front.type = back.type = WallType::disk;
    front.normal = {0, 1, 0};
    back.name = "back";
    back.point = {0, 0.040, 0};
    back.normal = {0, -1, 0};
    d.walls = {mantle, front, back};
  }
  LatticeFillDef fill;
  fill.material = "grain";
  fill.count = particles;
  fill.size.radius = 1.4e-3;
  fill.spacing_factor = 1.02;
  const double half = 0.042 / std::sqrt(2.0) - 1e-4;  // the square inscribed in the circle
  fill.region_min = {-half, 0.0002, -half};
  fill.region_max = {half, 0.0398, half};
  d.fills = {fill};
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
