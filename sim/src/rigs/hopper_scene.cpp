#include "graintwin/sim/rigs/hopper_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "graintwin/core/error.h"
#include "graintwin/sim/rigs/hopper_box_mesh.h"
#include "graintwin/sim/rigs/rig_scene_parts.h"
#include "graintwin/sim/rigs/rig_setup.h"

namespace graintwin::sim::rigs {

namespace {

constexpr double kPi = std::numbers::pi;

// The rectangular hopper: walls and holed base as one mesh `hopper` (64 rays around the hole).
void addHopperMesh(SimulationDef& def, const HopperRigDef& rig, const std::string& boundary,
                   double base_z) {
  MeshWallDef mesh;
  mesh.name = "hopper";
  mesh.material = boundary;
  const int rows = std::max(1, static_cast<int>(std::ceil(rig.wall_height / 0.02)));
  mesh.mesh = std::make_shared<TriangleMesh>(makeHopperBoxMesh(
      rig.width, rig.depth, rig.wall_height, 0.5 * rig.opening_diameter, 64, rows));
  mesh.source = "generated: rectangular hopper " + std::to_string(rig.width) + " x " +
                std::to_string(rig.depth) + " m";
  mesh.translation = {0, 0, base_z};
  def.meshes.push_back(mesh);
}

void addHopperWalls(SimulationDef& def, const HopperRigDef& rig, const std::string& boundary,
                    double base_z) {
  if (rig.shape == HopperShape::rectangular) return addHopperMesh(def, rig, boundary, base_z);
  const double r = 0.5 * rig.inner_diameter, r_open = 0.5 * rig.opening_diameter;
  def.walls.push_back(rigWall("hopper_wall", boundary, WallType::cylinder, {0, 0, base_z},
                              {0, 0, 1}, r, rig.wall_height, true));
  WallDef base = rigWall("hopper_base", boundary, WallType::annulus, {0, 0, base_z}, {0, 0, 1}, r);
  base.inner_radius = r_open;
  def.walls.push_back(base);
}

void addPlatformAndCatch(SimulationDef& def, const HopperRigDef& rig, const std::string& boundary,
                         HopperScene& scene) {
  scene.platform_wall = def.walls.size();
  def.walls.push_back(rigWall("platform", boundary, WallType::disk, {0, 0, 0}, {0, 0, 1},
                              0.5 * rig.platform_diameter));
  const double floor = -rig.catch_depth;
  def.walls.push_back(rigWall("catch_floor", boundary, WallType::plane, {0, 0, floor}, {0, 0, 1}));
  def.walls.push_back(rigWall("catch_rim", boundary, WallType::cylinder, {0, 0, floor}, {0, 0, 1},
                              0.5 * rig.catch_diameter, rig.catch_depth + rig.drop_height, true));
}

PourDef hopperPour(const HopperRigDef& rig, double base_z, double reach) {
  PourDef p;
  const double bottom = base_z + rig.wall_height - rig.pour_region_height;
  const double height = std::max(0.0, rig.pour_region_height - reach);
  if (rig.shape == HopperShape::rectangular) {
    p.region = PourRegion::box;
    const double hx = 0.5 * rig.width - 1.05 * reach, hy = 0.5 * rig.depth - 1.05 * reach;
    p.region_min = {-hx, -hy, bottom};
    p.region_max = {hx, hy, bottom + height};
  } else {
    p.region = PourRegion::cylinder;
    p.radius = rig.innerHalfWidth() - 1.05 * reach;
    p.center = {0, 0, bottom};
    p.height = height;
  }
  p.velocity = {0, 0, -rig.pour_speed};
  p.interval = 0.002;
  return p;
}

size_t fillCount(const HopperRigDef& rig, const MaterialSet& m) {
  const double packing =
      rig.packing_fraction > 0 ? rig.packing_fraction : m.fill_bulk_density / m.particle.density;
  const double r = rig.innerHalfWidth();
  // The fill covers the whole base, the shut opening included.
  const double area = rig.shape == HopperShape::rectangular ? rig.width * rig.depth : kPi * r * r;
  return static_cast<size_t>(std::llround(packing * area * rig.fill_height / meanVolume(m.size)));
}

}  // namespace

HopperScene buildHopperScene(const HopperRigDef& rig, const MaterialSet& m) {
  HopperScene scene;
  SimulationDef& def = scene.def;
  def.seed = rig.seed;
  def.threads = rig.threads;
  def.expected_impact_speed = rig.expected_impact_speed;
  def.wall_record_interval = 1.0 / rig.sampling_rate;
  scene.cohesion_pp = addRigMaterials(def, m);
  scene.base_z = rig.drop_height;
  scene.reach = reachRadius(m);
  if (rig.gate_clearance >= meanRadius(m.size))
    GT_INPUT_ERROR((InputLocation{rig.source, 0, 0, "gate.clearance_mm"}),
                   "the gate's clearance below the base must be below the mean particle radius (" +
                       std::to_string(meanRadius(m.size) * 1e3) + " mm)");
  scene.fill_count = fillCount(rig, m);
  scene.fill_mass = static_cast<double>(scene.fill_count) * meanVolume(m.size) * m.particle.density;
  def.pours =
      rigPours(m, hopperPour(rig, scene.base_z, scene.reach), scene.fill_count, rig.pour_rate);
  scene.pour_end = static_cast<double>(scene.fill_count) / rig.pour_rate + 0.002;
  const std::string& boundary = m.boundary.name;
  addHopperWalls(def, rig, boundary, scene.base_z);
  scene.gate_wall = def.walls.size();
  scene.gate_radius = 0.5 * rig.opening_diameter + 2 * scene.reach;
  def.walls.push_back(rigWall("gate", boundary, WallType::disk,
                              {0, 0, scene.base_z - rig.gate_clearance}, {0, 0, 1},
                              scene.gate_radius));
  addPlatformAndCatch(def, rig, boundary, scene);
  const double hopper_reach = rig.shape == HopperShape::rectangular
                                  ? 0.5 * std::hypot(rig.width, rig.depth)
                                  : rig.innerHalfWidth();
  const double side = std::max(0.5 * rig.catch_diameter, hopper_reach) + 0.02;
  def.domain_min = {-side, -side, -rig.catch_depth - 0.02};
  def.domain_max = {side, side, scene.base_z + rig.wall_height + 0.05};
  def.end_time = rig.fill_time_limit;
  def.snapshot_interval = rig.snapshot_interval;
  def.skin = rig.neighbor_skin;
  setRigTimeStep(def, rig.dt, rig.rayleigh_fraction, rig.collision_steps);
  def.rest_kinetic_energy = 0.5 * scene.fill_mass * rig.rest_speed * rig.rest_speed;
  def.rest_min_time = scene.pour_end + 0.1;
  return scene;
}

std::vector<MotionSegmentDef> gateMotion(const HopperScene& scene, const HopperRigDef& rig,
                                         double gate_time) {
  MotionSegmentDef seg;
  seg.start = gate_time;
  if (rig.gate == GateKind::slide) {
    const double half_x =
        rig.shape == HopperShape::rectangular ? 0.5 * rig.width : rig.innerHalfWidth();
    const double travel =
        rig.slide_travel > 0 ? rig.slide_travel : half_x + scene.gate_radius + 2 * scene.reach;
    seg.end = gate_time + travel / rig.slide_speed;
    seg.velocity = {rig.slide_speed, 0, 0};
  } else {
    // About +y through the hinge: omega_y > 0 turns the plate's +x side downward.
    seg.end = gate_time + rig.swing_angle / rig.swing_speed;
    seg.angular_velocity = {0, rig.swing_speed, 0};
    seg.pivot = {-scene.gate_radius, 0, scene.base_z - rig.gate_clearance};
  }
  return {seg};
}

GateTiming gateTiming(const HopperScene& scene, const HopperRigDef& rig) {
  const double r_open = 0.5 * rig.opening_diameter;
  if (rig.gate == GateKind::slide)
    return {(scene.gate_radius - r_open) / rig.slide_speed,
            (scene.gate_radius + r_open) / rig.slide_speed};
  return {0, std::min(rig.swing_angle, 0.5 * kPi) / rig.swing_speed};
}

}  // namespace graintwin::sim::rigs
