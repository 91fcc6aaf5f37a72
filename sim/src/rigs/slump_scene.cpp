#include "graintwin/sim/rigs/slump_scene.h"

#include <cmath>
#include <memory>
#include <numbers>

#include "graintwin/sim/rigs/half_tube_mesh.h"
#include "graintwin/sim/rigs/rig_scene_parts.h"
#include "graintwin/sim/rigs/rig_setup.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim::rigs {

namespace {

constexpr double kPi = std::numbers::pi;

// Frozen spheres of radius r on a hexagonal lattice within the base disk, tops at z = 0.
void addGranularBase(SimulationDef& def, const SlumpRigDef& rig, const std::string& material,
                     double r) {
  const double radius = 0.5 * rig.base_diameter - r;
  const double row = std::sqrt(3.0) * r;
  const int rows = static_cast<int>(std::ceil(radius / row));
  for (int j = -rows; j <= rows; ++j) {
    const double y = j * row;
    const double shift = (j % 2 != 0) ? r : 0.0;
    const int cols = static_cast<int>(std::ceil(radius / (2 * r))) + 1;
    for (int i = -cols; i <= cols; ++i) {
      const double x = 2 * r * i + shift;
      if (std::hypot(x, y) > radius) continue;
      SphereDef s;
      s.material = material;
      s.position = {x, y, -r};
      s.radius = r;
      s.frozen = true;
      def.spheres.push_back(s);
    }
  }
  def.walls.push_back(rigWall("base_support", material, WallType::disk, {0, 0, -2 * r}, {0, 0, 1},
                              0.5 * rig.base_diameter));
}

void addBaseAndCatch(SimulationDef& def, const SlumpRigDef& rig, const MaterialSet& m) {
  const std::string& grain = m.particle.name;
  const std::string& boundary = m.boundary.name;
  if (rig.base == BaseKind::granular) {
    addGranularBase(def, rig, grain, meanRadius(m.size));
  } else {
    def.walls.push_back(rigWall("base_plate", grain, WallType::disk, {0, 0, 0}, {0, 0, 1},
                                0.5 * rig.base_diameter));
  }
  const double floor = -rig.catch_depth;
  // The pipe's top ends below the base layer: a grain rolling over the base's edge meets the
  // pipe's rim, never its thin lateral surface from inside.
  const double pipe_top = rig.base == BaseKind::granular ? -2 * meanRadius(m.size) : 0.0;
  def.walls.push_back(rigWall("base_pipe", boundary, WallType::cylinder, {0, 0, floor}, {0, 0, 1},
                              0.5 * rig.base_diameter, pipe_top - floor, false));
  def.walls.push_back(rigWall("catch_floor", boundary, WallType::plane, {0, 0, floor}, {0, 0, 1}));
  def.walls.push_back(rigWall("catch_rim", boundary, WallType::cylinder, {0, 0, floor}, {0, 0, 1},
                              0.5 * rig.catch_diameter, rig.catch_depth + rig.tube_length, true));
}

void addTube(SimulationDef& def, const SlumpRigDef& rig, const MaterialSet& m) {
  const double r = 0.5 * rig.tube_inner_diameter;
  const int half = rig.tube_facets / 2;
  const double facet = kPi * r / half;
  const int rings = std::max(1, static_cast<int>(std::ceil(rig.tube_length / (8 * facet))));
  for (bool pos : {true, false}) {
    MeshWallDef mesh;
    mesh.name = pos ? "tube_pos_x" : "tube_neg_x";
    mesh.material = m.boundary.name;
    mesh.mesh =
        std::make_shared<TriangleMesh>(makeHalfTubeMesh(r, rig.tube_length, half, rings, pos));
    mesh.source = "generated: half tube, I.D. " + std::to_string(rig.tube_inner_diameter) + " m";
    mesh.translation = {0, 0, rig.tube_gap};
    def.meshes.push_back(mesh);
  }
}

// The pour into the tube's top: a cylinder inside the tube, below its rim.
std::vector<PourDef> pours(const SlumpRigDef& rig, const MaterialSet& m, size_t count,
                           double rmax) {
  PourDef p;
  p.region = PourRegion::cylinder;
  p.radius = 0.5 * rig.tube_inner_diameter - 1.05 * rmax;
  p.center = {0, 0, rig.tube_length - rig.pour_region_height};
  p.height = std::max(0.0, rig.pour_region_height - rmax);
  p.velocity = {0, 0, -rig.pour_speed};
  p.interval = 0.002;
  return rigPours(m, p, count, rig.pour_rate);
}

}  // namespace

SlumpScene buildSlumpScene(const SlumpRigDef& rig, const MaterialSet& m) {
  SlumpScene scene;
  SimulationDef& def = scene.def;
  def.seed = rig.seed;
  def.threads = rig.threads;
  def.expected_impact_speed = rig.expected_impact_speed;
  scene.cohesion_pp = addRigMaterials(def, m);
  const double r_tube = 0.5 * rig.tube_inner_diameter;
  const double packing =
      rig.packing_fraction > 0 ? rig.packing_fraction : m.fill_bulk_density / m.particle.density;
  const double volume = meanVolume(m.size);
  scene.fill_count =
      static_cast<size_t>(std::llround(packing * kPi * r_tube * r_tube * rig.fill_height / volume));
  scene.fill_mass = static_cast<double>(scene.fill_count) * volume * m.particle.density;
  const double rmax = reachRadius(m);
  def.pours = pours(rig, m, scene.fill_count, rmax);
  scene.pour_end = static_cast<double>(scene.fill_count) / rig.pour_rate + 0.002;
  addBaseAndCatch(def, rig, m);
  scene.tube_mesh_first = static_cast<int>(def.meshes.size());
  addTube(def, rig, m);
  const double side = 0.5 * rig.catch_diameter + 0.02;
  def.domain_min = {-side, -side, -rig.catch_depth - 0.02};
  def.domain_max = {side, side, rig.tube_length + rig.tube_gap + 0.05};
  def.end_time = rig.fill_time_limit;
  def.snapshot_interval = rig.snapshot_interval;
  setRigTimeStep(def, rig.dt, rig.rayleigh_fraction, rig.collision_steps);
  def.rest_kinetic_energy = restEnergy(scene, rig);
  def.rest_min_time = scene.pour_end + 0.1;
  return scene;
}

double restEnergy(const SlumpScene& scene, const SlumpRigDef& rig) {
  return 0.5 * scene.fill_mass * rig.rest_speed * rig.rest_speed;
}

SimulationDef releasedDef(const SlumpScene& scene, const SlumpRigDef& rig, double t0) {
  SimulationDef def = scene.def;
  for (int k = 0; k < 2; ++k) {
    MeshWallDef& mesh = def.meshes[scene.tube_mesh_first + k];
    MotionSegmentDef seg;
    seg.start = t0;
    if (rig.release == ReleaseKind::swing_arm) {
      const double side = k == 0 ? 1.0 : -1.0;  // tube_pos_x swings to +x
      seg.end = t0 + rig.swing_angle / rig.swing_speed;
      // About +y through a pivot above: omega_y < 0 moves the lower edge of the +x half to +x.
      seg.angular_velocity = {0, -side * rig.swing_speed, 0};
      seg.pivot = {side * rig.pivot_offset, 0, rig.pivot_height};
    } else {
      seg.end = t0 + rig.lift_distance / rig.lift_speed;
      seg.velocity = {0, 0, rig.lift_speed};
    }
    mesh.motion = {seg};
  }
  def.end_time = t0 + rig.slump_time_limit;
  def.rest_min_time = t0 + rig.slump_min_time;
  return def;
}

}  // namespace graintwin::sim::rigs
