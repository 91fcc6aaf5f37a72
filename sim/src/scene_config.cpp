#include "graintwin/sim/scene_config.h"

#include <filesystem>
#include <iostream>

#include "graintwin/sim/mesh/stl.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

namespace {

const Range kAnyVector = Range::any();

MotionSegmentDef readMotion(const ConfigTable& t) {
  MotionSegmentDef m;
  m.start = t.number("start_s", 0.0, Range::nonNegative());
  m.end = t.number("end_s", 1e30, Range::positive());
  if (!(m.end > m.start)) t.fail("end_s", "end_s must be after start_s");
  m.velocity = t.vec3("velocity_m_s", Vec3{}, kAnyVector);
  m.angular_velocity = t.vec3("angular_velocity_rad_s", Vec3{}, kAnyVector);
  m.pivot = t.vec3("pivot_m", Vec3{}, kAnyVector);
  return m;
}

}  // namespace

MaterialDef readMaterial(const ConfigTable& t) {
  MaterialDef m;
  m.name = t.string("name");
  m.youngs_modulus = t.number("youngs_modulus_pa", Range::positive());
  m.poisson_ratio = t.number("poisson_ratio", 0.35, Range::open(-1, 0.5));
  m.density = t.number("density_kg_m3", Range::positive());
  return m;
}

InteractionDef readInteraction(const ConfigTable& t) {
  InteractionDef i;
  const std::vector<std::string> pair = t.strings("materials");
  if (pair.size() != 2) t.fail("materials", "expected two material names, [\"a\", \"b\"]");
  i.material_a = pair[0];
  i.material_b = pair[1];
  i.static_friction = t.number("static_friction", Range::nonNegative());
  i.rolling_friction = t.number("rolling_friction", 0.0, Range::nonNegative());
  i.restitution = t.number("restitution", Range::leftOpen(0, 1));
  i.rolling_damping = t.number("rolling_damping", 0.3, Range::closed(0, 1));
  i.limit_normal_force = t.boolean("limit_normal_force", false);
  i.cohesion_energy_density = t.number("cohesion_energy_density_j_m3", 0.0, Range::nonNegative());
  i.surface_tension = t.number("surface_tension_n_m", i.surface_tension, Range::nonNegative());
  i.contact_angle = t.number("contact_angle_deg", 0.0, Range::rightOpen(0, 90)) * M_PI / 180.0;
  i.bridge_volume = t.number("bridge_volume_m3", 0.0, Range::nonNegative());
  i.moisture_content = t.number("moisture_content_wb", 0.0, Range::rightOpen(0, 1));
  i.liquid_density = t.number("liquid_density_kg_m3", i.liquid_density, Range::positive());
  i.bridges_per_particle = t.number("bridges_per_particle", i.bridges_per_particle, Range::positive());
  return i;
}

SizeDistributionDef readSizeDistribution(const ConfigTable& t) {
  using Kind = SizeDistributionDef::Kind;
  SizeDistributionDef d;
  const std::string kind =
      t.choice("distribution", "constant", {"constant", "discrete", "uniform", "lognormal", "normal"});
  d.basis = t.choice("basis", "number", {"number", "mass"}) == "mass" ? SizeDistributionDef::Basis::mass
                                                                      : SizeDistributionDef::Basis::number;
  if (kind == "constant") {
    d.kind = Kind::constant;
    d.radius = t.number("radius_m", Range::positive());
  } else if (kind == "discrete") {
    d.kind = Kind::discrete;
    d.radii = t.numbers("radii_m", Range::positive());
    d.fractions = t.numbers("fractions", Range::nonNegative());
    if (d.radii.size() != d.fractions.size())
      t.fail("fractions", "needs one fraction per radius (" + std::to_string(d.radii.size()) + ")");
  } else {
    d.kind = kind == "uniform" ? Kind::uniform : kind == "lognormal" ? Kind::lognormal : Kind::normal;
    d.min_radius = t.number("min_radius_m", Range::positive());
    d.max_radius = t.number("max_radius_m", Range::positive());
    if (d.max_radius < d.min_radius) t.fail("max_radius_m", "must be >= min_radius_m");
    if (d.kind == Kind::lognormal) {
      d.median_radius = t.number("median_radius_m", Range::positive());
      d.sigma = t.number("sigma", Range::nonNegative());
    } else if (d.kind == Kind::normal) {
      d.mean_radius = t.number("mean_radius_m", Range::positive());
      d.std_radius = t.number("std_radius_m", Range::nonNegative());
    }
  }
  const std::string problem = validate(d);
  if (!problem.empty()) t.fail("distribution", problem);
  return d;
}

MeshWallDef readMeshWall(const ConfigTable& t) {
  MeshWallDef m;
  m.name = t.string("name");
  m.material = t.string("material");
  const std::string file = t.string("file");
  const std::string units = t.choice("units", {"mm", "m"});
  // A relative path is relative to the config file's folder.
  std::filesystem::path path(file);
  if (path.is_relative()) path = std::filesystem::path(t.file()).parent_path() / path;
  if (!std::filesystem::exists(path)) t.fail("file", "no such mesh file: " + path.string());
  m.source = path.string();
  StlReport report;
  m.mesh = std::make_shared<const TriangleMesh>(
      readStl(path.string(), units == "mm" ? 1e-3 : 1.0, &report));
  printStlWarnings(report, path.string(), m.name);
  m.translation = t.vec3("translation_m", Vec3{}, kAnyVector);
  const Vec3 axis = t.vec3("rotation_axis", Vec3{0, 0, 1}, kAnyVector);
  if (norm(axis) == 0) t.fail("rotation_axis", "must not be zero");
  const double angle = t.number("rotation_deg", 0.0, Range::any()) * M_PI / 180.0;
  m.orientation = Quaternion::fromAxisAngle(normalizedOrZero(axis), angle);
  for (const auto& seg : t.tables("motion")) m.motion.push_back(readMotion(seg));
  m.remove_at = t.number("remove_at_s", 0.0, Range::nonNegative());
  return m;
}

void printStlWarnings(const StlReport& report, const std::string& file,
                      const std::string& mesh_name) {
  for (const auto& w : report.warnings)  // dropped slivers, normals against the winding
    std::cerr << "warning: " << file << " (mesh '" << mesh_name << "'): " << w << "\n";
}

PourDef readPour(const ConfigTable& t) {
  PourDef p;
  p.material = t.string("material");
  p.shape = t.string("shape", "");
  p.method = t.choice("method", "attempts", {"attempts", "pack"}) == "pack" ? PourMethod::pack
                                                                            : PourMethod::attempts;
  if (p.method == PourMethod::pack && t.contains("solid_fraction")) {
    p.solid_fraction = t.number("solid_fraction", Range::open(0, 0.74));
    if (t.contains("count")) t.fail("count", "give count or solid_fraction, not both");
  } else {
    p.count = static_cast<size_t>(t.integer("count", Range::closed(1, 1e9)));
  }
  p.size = readSizeDistribution(t.table("size"));
  const std::string region = t.choice("region", "box", {"box", "cylinder", "mesh"});
  p.region = region == "box" ? PourRegion::box : region == "cylinder" ? PourRegion::cylinder : PourRegion::mesh;
  if (p.region == PourRegion::mesh) {
    p.mesh = t.string("mesh");
  } else if (p.region == PourRegion::box) {
    p.region_min = t.vec3("region_min_m", kAnyVector);
    p.region_max = t.vec3("region_max_m", kAnyVector);
  } else {
    p.center = t.vec3("center_m", kAnyVector);
    p.radius = t.number("radius_m", Range::positive());
    p.height = t.number("height_m", Range::nonNegative());
  }
  p.rate = t.number("rate_per_s", 0.0, Range::nonNegative());
  p.start = t.number("start_s", 0.0, Range::nonNegative());
  p.interval = t.number("interval_s", p.interval, Range::positive());
  p.velocity = t.vec3("velocity_m_s", Vec3{}, kAnyVector);
  p.velocity_jitter = t.number("velocity_jitter_m_s", 0.0, Range::nonNegative());
  if (p.method == PourMethod::pack && t.contains("attempts"))
    t.fail("attempts", "method \"pack\" samples where room is left and takes no attempt count");
  p.attempts = static_cast<int>(t.integer("attempts", p.attempts, Range::closed(1, 100000)));
  return p;
}

ClumpShapeDef readClumpShape(const ConfigTable& t) {
  ClumpShapeDef shape;
  shape.name = t.string("name");
  shape.scale = t.number("scale", 1.0, Range::positive());
  for (const auto& m : t.tables("sphere"))
    shape.members.push_back({m.vec3("center_m", kAnyVector), m.number("radius_m", Range::positive())});
  if (shape.members.empty()) t.fail("sphere", "a clump shape needs at least one [[shape.sphere]]");
  if (const std::string problem = shapeProblem(shape); !problem.empty())
    t.fail("sphere", "shape '" + shape.name + "': " + problem);
  return shape;
}

WallDef readWall(const ConfigTable& t) {
  WallDef w;
  w.name = t.string("name");
  w.material = t.string("material");
  const std::string type = t.choice("type", {"plane", "disk", "annulus", "cylinder"});
  w.type = type == "plane" ? WallType::plane
           : type == "disk" ? WallType::disk
           : type == "annulus" ? WallType::annulus
                               : WallType::cylinder;
  w.point = t.vec3("point_m", kAnyVector);
  w.normal = t.vec3(w.type == WallType::cylinder ? "axis" : "normal", kAnyVector);
  if (norm(w.normal) == 0) t.fail(w.type == WallType::cylinder ? "axis" : "normal", "must not be zero");
  w.normal = normalizedOrZero(w.normal);
  if (w.type != WallType::plane) w.radius = t.number("radius_m", Range::positive());
  if (w.type == WallType::annulus) {
    w.inner_radius = t.number("inner_radius_m", Range::nonNegative());
    if (w.inner_radius >= w.radius) t.fail("inner_radius_m", "must be below radius_m");
  }
  if (w.type == WallType::cylinder) {
    w.length = t.number("length_m", Range::positive());
    w.inside = t.boolean("inside", true);
  }
  for (const auto& m : t.tables("motion")) w.motion.push_back(readMotion(m));
  w.remove_at = t.number("remove_at_s", 0.0, Range::nonNegative());
  return w;
}

SinkDef readSink(const ConfigTable& t) {
  SinkDef sink;
  sink.name = t.string("name");
  sink.region_min = t.vec3("region_min_m", kAnyVector);
  sink.region_max = t.vec3("region_max_m", kAnyVector);
  return sink;
}

SimulationDef readSimulationDef(const ConfigTable& root) {
  SimulationDef d;
  const ConfigTable s = root.table("simulation");
  d.dt = s.number("dt_s", Range::positive());
  d.end_time = s.number("end_time_s", Range::positive());
  d.gravity = s.vec3("gravity_m_s2", d.gravity, kAnyVector);
  d.domain_min = s.vec3("domain_min_m", kAnyVector);
  d.domain_max = s.vec3("domain_max_m", kAnyVector);
  d.leaving_domain = s.choice("leaving_domain", "stop", {"stop", "delete"}) == "delete"
                         ? LeavingDomain::remove
                         : LeavingDomain::stop;
  d.skin = s.number("skin_m", 0.0, Range::nonNegative());
  d.threads = static_cast<int>(s.integer("threads", 0, Range::closed(0, 1024)));
  d.seed = static_cast<std::uint64_t>(s.integer("seed", 1, Range::nonNegative()));
  const std::string rolling = s.choice("rolling_model", "edem", {"edem", "cdt", "epsd", "none"});
  d.rolling_model = *rollingModelFromName(rolling);
  const std::string cohesion = s.choice("cohesion_model", "none", {"none", "linear", "capillary"});
  d.cohesion_model = *cohesionModelFromName(cohesion);
  d.snapshot_interval = s.number("snapshot_interval_s", 0.0, Range::nonNegative());
  d.wall_record_interval = s.number("wall_record_interval_s", 1e-3, Range::positive());
  d.wall_force_sampling =
      s.choice("wall_force_sampling", "mean", {"mean", "sample"}) == "mean" ? WallForceSampling::mean
                                                                           : WallForceSampling::sample;
  d.max_speed = s.number("max_speed_m_s", d.max_speed, Range::positive());
  d.expected_impact_speed = s.number("expected_impact_speed_m_s", 0.0, Range::nonNegative());
  d.allow_unsafe_dt = s.boolean("allow_unsafe_dt", false);
  d.rest_kinetic_energy = s.number("rest_kinetic_energy_j", 0.0, Range::nonNegative());
  d.rest_min_time = s.number("rest_min_time_s", 0.0, Range::nonNegative());

  for (const auto& t : root.tables("material")) d.materials.push_back(readMaterial(t));
  for (const auto& t : root.tables("interaction")) d.interactions.push_back(readInteraction(t));
  for (const auto& t : root.tables("shape")) d.shapes.push_back(readClumpShape(t));
  for (const auto& t : root.tables("sphere")) {
    SphereDef sp;
    sp.material = t.string("material");
    sp.position = t.vec3("position_m", kAnyVector);
    sp.radius = t.number("radius_m", Range::positive());
    sp.velocity = t.vec3("velocity_m_s", Vec3{}, kAnyVector);
    sp.angular_velocity = t.vec3("angular_velocity_rad_s", Vec3{}, kAnyVector);
    sp.frozen = t.boolean("frozen", false);
    d.spheres.push_back(sp);
  }
  for (const auto& t : root.tables("fill")) {
    LatticeFillDef f;
    f.material = t.string("material");
    f.shape = t.string("shape", "");
    f.count = static_cast<size_t>(t.integer("count", Range::closed(1, 1e9)));
    f.size = readSizeDistribution(t.table("size"));
    f.region_min = t.vec3("region_min_m", kAnyVector);
    f.region_max = t.vec3("region_max_m", kAnyVector);
    f.spacing_factor = t.number("spacing_factor", 1.05, Range::closed(1, 100));
    f.velocity = t.vec3("velocity_m_s", Vec3{}, kAnyVector);
    f.velocity_jitter = t.number("velocity_jitter_m_s", 0.0, Range::nonNegative());
    d.fills.push_back(f);
  }
  for (const auto& t : root.tables("pour")) d.pours.push_back(readPour(t));
  for (const auto& t : root.tables("wall")) d.walls.push_back(readWall(t));
  for (const auto& t : root.tables("mesh")) d.meshes.push_back(readMeshWall(t));
  for (const auto& t : root.tables("sink")) d.sinks.push_back(readSink(t));

  // Cross-field checks, reported at the file (the definition-level key names the field).
  try {
    validate(d);
  } catch (const InputError& e) {
    InputLocation loc = e.location();
    loc.file = root.file();
    GT_INPUT_ERROR(loc, e.detail());
  }
  return d;
}

}  // namespace graintwin::sim
