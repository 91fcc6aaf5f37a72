#include "graintwin/sim/rigs/slump_scene.h"

#include <cmath>
#include <memory>
#include <numbers>

#include "graintwin/sim/rigs/half_tube_mesh.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim::rigs {

namespace {

constexpr double kPi = std::numbers::pi;

WallDef wall(const std::string& name, const std::string& material, WallType type, Vec3 point,
             Vec3 normal, double radius = 0, double length = 0, bool inside = true) {
  WallDef w;
  w.name = name;
  w.material = material;
  w.type = type;
  w.point = point;
  w.normal = normal;
  w.radius = radius;
  w.length = length;
  w.inside = inside;
  return w;
}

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
  def.walls.push_back(wall("base_support", material, WallType::disk, {0, 0, -2 * r}, {0, 0, 1},
                           0.5 * rig.base_diameter));
}

void addBaseAndCatch(SimulationDef& def, const SlumpRigDef& rig, const MaterialSet& m) {
  const std::string& grain = m.particle.name;
  const std::string& boundary = m.boundary.name;
  if (rig.base == BaseKind::granular) {
    addGranularBase(def, rig, grain, meanRadius(m.size));
  } else {
    def.walls.push_back(
        wall("base_plate", grain, WallType::disk, {0, 0, 0}, {0, 0, 1}, 0.5 * rig.base_diameter));
  }
  const double floor = -rig.catch_depth;
  // The pipe's top ends below the base layer: a grain rolling over the base's edge meets the
  // pipe's rim, never its thin lateral surface from inside.
  const double pipe_top = rig.base == BaseKind::granular ? -2 * meanRadius(m.size) : 0.0;
  def.walls.push_back(wall("base_pipe", boundary, WallType::cylinder, {0, 0, floor}, {0, 0, 1},
                           0.5 * rig.base_diameter, pipe_top - floor, false));
  def.walls.push_back(wall("catch_floor", boundary, WallType::plane, {0, 0, floor}, {0, 0, 1}));
  def.walls.push_back(wall("catch_rim", boundary, WallType::cylinder, {0, 0, floor}, {0, 0, 1},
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

std::vector<PourDef> pours(const SlumpRigDef& rig, const MaterialSet& m, size_t count,
                           double rmax) {
  PourDef p;
  p.material = m.particle.name;
  p.size = m.size;
  p.region = PourRegion::cylinder;
  p.radius = 0.5 * rig.tube_inner_diameter - 1.05 * rmax;
  p.center = {0, 0, rig.tube_length - rig.pour_region_height};
  p.height = std::max(0.0, rig.pour_region_height - rmax);
  p.velocity = {0, 0, -rig.pour_speed};
  p.interval = 0.002;
  if (m.shapes.empty()) {
    p.count = count;
    p.rate = rig.pour_rate;
    return {p};
  }
  double total = 0;
  for (const auto& s : m.shapes) total += s.fraction;
  std::vector<PourDef> out;
  for (const auto& s : m.shapes) {
    PourDef q = p;
    q.shape = s.shape.name;
    q.count = std::max<size_t>(1, static_cast<size_t>(std::llround(count * s.fraction / total)));
    q.rate = rig.pour_rate * s.fraction / total;
    out.push_back(q);
  }
  return out;
}

// Largest radius a particle can reach from its centre [m] (clumps: the bounding radius).
double reachRadius(const MaterialSet& m) {
  double rmax = maxRadius(m.size);
  double factor = 1;
  for (const auto& s : m.shapes) {
    const ClumpShapeProperties p = computeShapeProperties(s.shape, 40);
    factor = std::max(factor, p.bounding_radius / p.equivalent_radius);
  }
  return rmax * factor;
}

void addMaterials(SimulationDef& def, const MaterialSet& m, SlumpScene& scene) {
  def.materials = {m.particle, m.boundary};
  InteractionDef pp = m.particle_particle, pb = m.particle_boundary;
  scene.cohesion_pp = effectiveCohesion(pp.cohesion_energy_density, m);
  pp.cohesion_energy_density = scene.cohesion_pp;
  pb.cohesion_energy_density = effectiveCohesion(pb.cohesion_energy_density, m);
  def.interactions = {pp, pb};
  def.rolling_model = m.rolling_model;
  def.cohesion_model = m.cohesion_model;
  for (const auto& s : m.shapes) def.shapes.push_back(s.shape);
}

}  // namespace

SlumpScene buildSlumpScene(const SlumpRigDef& rig, const MaterialSet& m) {
  SlumpScene scene;
  SimulationDef& def = scene.def;
  def.seed = rig.seed;
  def.threads = rig.threads;
  def.expected_impact_speed = rig.expected_impact_speed;
  addMaterials(def, m, scene);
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
  def.dt = 1e-5;  // placeholder for the advice below
  const TimeStepAdvice advice = adviseTimeStep(def);
  def.dt = rig.dt > 0 ? rig.dt
                      : std::min(rig.rayleigh_fraction * advice.rayleigh_time,
                                 advice.collision_time / rig.collision_steps);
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
