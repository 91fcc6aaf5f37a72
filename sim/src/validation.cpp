// Checks of a SimulationDef that do not depend on where it came from, and time-step advice.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "domain_box.h"

#include "graintwin/core/config.h"
#include "graintwin/core/error.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

namespace {

[[noreturn]] void refuse(const std::string& key, const std::string& message) {
  GT_INPUT_ERROR((InputLocation{"", 0, 0, key}), message);
}

void requireRange(const std::string& key, double v, Range range) {
  if (!range.contains(v)) {
    std::ostringstream s;
    s << "value " << v << " is out of range; valid range " << range.describe();
    refuse(key, s.str());
  }
}

const MaterialDef* findMaterial(const SimulationDef& def, const std::string& name) {
  for (const auto& m : def.materials)
    if (m.name == name) return &m;
  return nullptr;
}

void requireMaterial(const SimulationDef& def, const std::string& key, const std::string& name) {
  if (findMaterial(def, name)) return;
  std::string list;
  for (const auto& m : def.materials) list += (list.empty() ? "'" : ", '") + m.name + "'";
  refuse(key, "unknown material '" + name + "'; defined: " + (list.empty() ? "none" : list));
}

void validateMeshes(const SimulationDef& def, std::set<std::string>& names);
void validateSinks(const SimulationDef& def);

// A removal time is 0 (never) or reaches at least step 1: the wall acts at the start.
void requireRemoval(const SimulationDef& def, const std::string& key, double remove_at) {
  requireRange(key, remove_at, Range::nonNegative());
  if (remove_at > 0 && removalStep(remove_at, def.dt) < 1)
    refuse(key, "a removal time must be at least half a time step (dt_s = " +
                    std::to_string(def.dt) + " s), or 0 for never");
}

// As the engine's blow-up check (a particle centre outside the domain stops the run).
bool insideDomain(const SimulationDef& def, const Vec3& x) {
  return inside(x, def.domain_min, def.domain_max);
}

std::string domainText(const SimulationDef& def) {
  return vecText(def.domain_min) + " - " + vecText(def.domain_max) +
         " m (simulation.domain_min_m, domain_max_m)";
}

}  // namespace

void validate(const SimulationDef& def) {
  requireRange("simulation.dt_s", def.dt, Range::positive());
  requireRange("simulation.end_time_s", def.end_time, Range::positive());
  requireRange("simulation.skin_m", def.skin, Range::nonNegative());
  requireRange("simulation.max_speed_m_s", def.max_speed, Range::positive());
  requireRange("simulation.wall_record_interval_s", def.wall_record_interval, Range::positive());
  requireRange("simulation.snapshot_interval_s", def.snapshot_interval, Range::nonNegative());
  if (def.snapshot_interval > 0 && def.snapshot_interval < def.dt) {
    std::ostringstream s;
    s << "value " << def.snapshot_interval << " s is below the time step dt_s = " << def.dt
      << " s; a snapshot interval must be 0 (first and last states only) or >= dt_s";
    refuse("simulation.snapshot_interval_s", s.str());
  }
  if (!(def.domain_min.x < def.domain_max.x && def.domain_min.y < def.domain_max.y &&
        def.domain_min.z < def.domain_max.z))
    refuse("simulation.domain_max_m", "domain_max must exceed domain_min in every component");
  std::set<std::string> names;
  for (size_t m = 0; m < def.materials.size(); ++m) {
    const auto& mat = def.materials[m];
    const std::string key = "material[" + std::to_string(m) + "]";
    if (mat.name.empty()) refuse(key + ".name", "a material needs a name");
    if (!names.insert(mat.name).second) refuse(key + ".name", "duplicate material '" + mat.name + "'");
    requireRange(key + ".youngs_modulus_pa", mat.youngs_modulus, Range::positive());
    requireRange(key + ".poisson_ratio", mat.poisson_ratio, Range::open(-1, 0.5));
    requireRange(key + ".density_kg_m3", mat.density, Range::positive());
  }
  std::map<std::pair<std::string, std::string>, size_t> pairs;  // -> the interaction defining it
  for (size_t k = 0; k < def.interactions.size(); ++k) {
    const auto& i = def.interactions[k];
    const std::string key = "interaction[" + std::to_string(k) + "]";
    requireMaterial(def, key + ".materials", i.material_a);
    requireMaterial(def, key + ".materials", i.material_b);
    const auto pair = std::minmax(i.material_a, i.material_b);
    if (const auto [at, fresh] = pairs.emplace(pair, k); !fresh)
      refuse(key + ".materials", "duplicate [[interaction]] for '" + i.material_a + "' and '" +
                                     i.material_b + "': interaction[" + std::to_string(at->second) +
                                     "] already defines this pair");
    requireRange(key + ".static_friction", i.static_friction, Range::nonNegative());
    requireRange(key + ".rolling_friction", i.rolling_friction, Range::nonNegative());
    requireRange(key + ".restitution", i.restitution, Range::leftOpen(0, 1));
    requireRange(key + ".rolling_damping", i.rolling_damping, Range::closed(0, 1));
    requireRange(key + ".cohesion_energy_density_j_m3", i.cohesion_energy_density, Range::nonNegative());
    requireRange(key + ".surface_tension_n_m", i.surface_tension, Range::nonNegative());
    requireRange(key + ".contact_angle_deg", i.contact_angle * 180 / M_PI, Range::rightOpen(0, 90));
    requireRange(key + ".bridge_volume_m3", i.bridge_volume, Range::nonNegative());
    requireRange(key + ".moisture_content_wb", i.moisture_content, Range::rightOpen(0, 1));
    requireRange(key + ".liquid_density_kg_m3", i.liquid_density, Range::positive());
    requireRange(key + ".bridges_per_particle", i.bridges_per_particle, Range::positive());
    if (def.cohesion_model == CohesionModelKind::capillary && i.surface_tension > 0 &&
        i.bridge_volume <= 0 && i.moisture_content <= 0)
      refuse(key + ".bridge_volume_m3",
             "the capillary model needs a bridge volume (bridge_volume_m3) or a moisture content (moisture_content_wb)");
  }
  names.clear();
  for (size_t k = 0; k < def.shapes.size(); ++k) {
    const auto& sh = def.shapes[k];
    const std::string key = "shape[" + std::to_string(k) + "]";
    if (sh.name.empty()) refuse(key + ".name", "a clump shape needs a name");
    if (!names.insert(sh.name).second) refuse(key + ".name", "duplicate shape '" + sh.name + "'");
    requireRange(key + ".scale", sh.scale, Range::positive());
    if (sh.members.empty()) refuse(key + ".sphere", "a clump shape needs at least one [[shape.sphere]]");
    for (size_t m = 0; m < sh.members.size(); ++m)
      requireRange(key + ".sphere[" + std::to_string(m) + "].radius_m", sh.members[m].radius, Range::positive());
    if (const std::string problem = shapeProblem(sh); !problem.empty())
      refuse(key + ".sphere", "shape '" + sh.name + "': " + problem);
  }
  for (size_t k = 0; k < def.spheres.size(); ++k) {
    const auto& s = def.spheres[k];
    const std::string key = "sphere[" + std::to_string(k) + "]";
    requireMaterial(def, key + ".material", s.material);
    requireRange(key + ".radius_m", s.radius, Range::positive());
    if (!s.frozen && !insideDomain(def, s.position))  // it would "blow up" at the first step
      refuse(key + ".position_m",
             "the position " + vecText(s.position) + " m is outside the domain " + domainText(def));
  }
  for (size_t k = 0; k < def.fills.size(); ++k) {
    const auto& f = def.fills[k];
    const std::string key = "fill[" + std::to_string(k) + "]";
    requireMaterial(def, key + ".material", f.material);
    if (!f.shape.empty() && std::none_of(def.shapes.begin(), def.shapes.end(),
                                         [&](const ClumpShapeDef& s) { return s.name == f.shape; }))
      refuse(key + ".shape", "unknown clump shape '" + f.shape + "'");
    requireRange(key + ".count", static_cast<double>(f.count), Range::positive());
    requireRange(key + ".spacing_factor", f.spacing_factor, Range::closed(1, 100));
    requireRange(key + ".velocity_jitter_m_s", f.velocity_jitter, Range::nonNegative());
    const std::string problem = validate(f.size);
    if (!problem.empty()) refuse(key + ".size", problem);
  }
  for (size_t k = 0; k < def.pours.size(); ++k) {
    const auto& pour = def.pours[k];
    const std::string key = "pour[" + std::to_string(k) + "]";
    requireMaterial(def, key + ".material", pour.material);
    if (!pour.shape.empty() && std::none_of(def.shapes.begin(), def.shapes.end(),
                                            [&](const ClumpShapeDef& s) { return s.name == pour.shape; }))
      refuse(key + ".shape", "unknown clump shape '" + pour.shape + "'");
    if (pour.method == PourMethod::pack) {
      requireRange(key + ".solid_fraction", pour.solid_fraction, Range::rightOpen(0, 0.74));
      if (pour.rate > 0)
        refuse(key + ".rate_per_s",
               "method \"pack\" places everything at once: rate_per_s must be 0");
    } else if (pour.solid_fraction > 0) {
      refuse(key + ".solid_fraction", "solid_fraction needs method = \"pack\"");
    }
    if (pour.solid_fraction <= 0)
      requireRange(key + ".count", static_cast<double>(pour.count), Range::positive());
    requireRange(key + ".rate_per_s", pour.rate, Range::nonNegative());
    requireRange(key + ".interval_s", pour.interval, Range::positive());
    requireRange(key + ".start_s", pour.start, Range::nonNegative());
    requireRange(key + ".attempts", pour.attempts, Range::closed(1, 100000));
    requireRange(key + ".velocity_jitter_m_s", pour.velocity_jitter, Range::nonNegative());
    const std::string problem = validate(pour.size);
    if (!problem.empty()) refuse(key + ".size", problem);
    if (pour.region == PourRegion::mesh) {
      const auto m = std::find_if(def.meshes.begin(), def.meshes.end(),
                                  [&](const MeshWallDef& w) { return w.name == pour.mesh; });
      if (m == def.meshes.end()) refuse(key + ".mesh", "unknown mesh '" + pour.mesh + "'");
      if (m->mesh && m->mesh->boundaryEdgeCount() > 0)
        refuse(key + ".mesh", "mesh '" + pour.mesh + "' is not closed (" +
                                  std::to_string(m->mesh->boundaryEdgeCount()) +
                                  " boundary edges): it has no inside to fill");
    } else if (pour.region == PourRegion::box) {
      if (!(pour.region_min.x < pour.region_max.x && pour.region_min.y < pour.region_max.y &&
            pour.region_min.z <= pour.region_max.z))
        refuse(key + ".region_max_m", "must exceed region_min_m in x and y, and not be below it in z");
      // Particles are inserted anywhere in the region: all of it must be in the domain.
      for (const auto& [corner, name] : {std::pair{pour.region_min, ".region_min_m"},
                                         std::pair{pour.region_max, ".region_max_m"}})
        if (!insideDomain(def, corner))
          refuse(key + name, "the pour region " + vecText(pour.region_min) + " - " +
                                 vecText(pour.region_max) + " m reaches outside the domain " +
                                 domainText(def));
    } else {
      requireRange(key + ".radius_m", pour.radius, Range::positive());
      requireRange(key + ".height_m", pour.height, Range::nonNegative());
      const Vec3 lo = pour.center - Vec3{pour.radius, pour.radius, 0};
      const Vec3 hi = pour.center + Vec3{pour.radius, pour.radius, pour.height};
      if (!insideDomain(def, lo) || !insideDomain(def, hi))
        refuse(key + ".center_m", "the pour cylinder (centre " + vecText(pour.center) +
                                      " m, radius and height) reaches outside the domain " +
                                      domainText(def));
    }
  }
  names.clear();
  for (size_t k = 0; k < def.walls.size(); ++k) {
    const auto& w = def.walls[k];
    const std::string key = "wall[" + std::to_string(k) + "]";
    if (w.name.empty()) refuse(key + ".name", "a wall needs a name");
    if (!names.insert(w.name).second) refuse(key + ".name", "duplicate wall '" + w.name + "'");
    requireMaterial(def, key + ".material", w.material);
    if (norm(w.normal) == 0) refuse(key + ".normal", "the normal (axis) must not be zero");
    if (w.type != WallType::plane) requireRange(key + ".radius_m", w.radius, Range::positive());
    if (w.type == WallType::annulus)
      requireRange(key + ".inner_radius_m", w.inner_radius, Range::rightOpen(0, w.radius));
    if (w.type == WallType::cylinder) requireRange(key + ".length_m", w.length, Range::positive());
    for (size_t s = 0; s < w.motion.size(); ++s)
      if (!(w.motion[s].end > w.motion[s].start))
        refuse(key + ".motion[" + std::to_string(s) + "].end_s", "end must be after start");
    requireRemoval(def, key + ".remove_at_s", w.remove_at);
  }
  validateMeshes(def, names);
  validateSinks(def);
}

namespace {
void validateMeshes(const SimulationDef& def, std::set<std::string>& names) {
  for (size_t k = 0; k < def.meshes.size(); ++k) {
    const auto& m = def.meshes[k];
    const std::string key = "mesh[" + std::to_string(k) + "]";
    if (m.name.empty()) refuse(key + ".name", "a mesh needs a name");
    if (!names.insert(m.name).second) refuse(key + ".name", "duplicate wall or mesh '" + m.name + "'");
    requireMaterial(def, key + ".material", m.material);
    if (!m.mesh || m.mesh->triangleCount() == 0) refuse(key + ".file", "the mesh has no triangles");
    for (size_t s = 0; s < m.motion.size(); ++s)
      if (!(m.motion[s].end > m.motion[s].start))
        refuse(key + ".motion[" + std::to_string(s) + "].end_s", "end must be after start");
    requireRemoval(def, key + ".remove_at_s", m.remove_at);
  }
}

void validateSinks(const SimulationDef& def) {
  std::set<std::string> names;
  for (size_t k = 0; k < def.sinks.size(); ++k) {
    const SinkDef& sink = def.sinks[k];
    const std::string key = "sink[" + std::to_string(k) + "]";
    if (sink.name.empty()) refuse(key + ".name", "a sink needs a name");
    if (sink.name == "domain") refuse(key + ".name", "'domain' names the domain's own count");
    if (!names.insert(sink.name).second)
      refuse(key + ".name", "duplicate sink '" + sink.name + "'");
    if (!(sink.region_min.x < sink.region_max.x && sink.region_min.y < sink.region_max.y &&
          sink.region_min.z < sink.region_max.z))
      refuse(key + ".region_max_m", "region_max_m must exceed region_min_m in every component");
  }
}
}  // namespace

TimeStepAdvice adviseTimeStep(const SimulationDef& def) {
  TimeStepAdvice a;
  a.rayleigh_time = a.collision_time = std::numeric_limits<double>::infinity();
  double speed = def.expected_impact_speed;
  if (speed <= 0) {
    // Free fall over the domain height, at least 0.5 m/s.
    const double height = def.domain_max.z - def.domain_min.z;
    speed = std::max(0.5, std::sqrt(2 * norm(def.gravity) * height));
  }
  auto consider = [&](const std::string& material, double r, double v0) {
    const MaterialDef* m = findMaterial(def, material);
    if (!m) return;
    a.rayleigh_time = std::min(a.rayleigh_time, rayleighTime(r, m->density, m->youngs_modulus, m->poisson_ratio));
    const double mass = m->density * 4.0 / 3.0 * M_PI * r * r * r;
    const double E_pp = effectiveYoungsModulus(m->youngs_modulus, m->poisson_ratio, m->youngs_modulus, m->poisson_ratio);
    const double v = std::max(speed, v0);
    a.collision_time = std::min(a.collision_time, hertzCollisionTime(0.5 * mass, 0.5 * r, E_pp, v));
    for (const auto& w : def.walls) {
      const MaterialDef* wm = findMaterial(def, w.material);
      if (!wm) continue;
      const double E_pw = effectiveYoungsModulus(m->youngs_modulus, m->poisson_ratio, wm->youngs_modulus, wm->poisson_ratio);
      a.collision_time = std::min(a.collision_time, hertzCollisionTime(mass, r, E_pw, v));
    }
  };
  for (const auto& s : def.spheres) consider(s.material, s.radius, norm(s.velocity));
  for (const auto& f : def.fills) {
    if (!validate(f.size).empty()) continue;
    const double r_min = f.size.kind == SizeDistributionDef::Kind::constant ? f.size.radius
                         : f.size.kind == SizeDistributionDef::Kind::discrete
                             ? *std::min_element(f.size.radii.begin(), f.size.radii.end())
                             : f.size.min_radius;
    consider(f.material, r_min, norm(f.velocity) + std::sqrt(3.0) * f.velocity_jitter);
  }
  for (const auto& p : def.pours) {
    if (!validate(p.size).empty()) continue;
    const double r_min = p.size.kind == SizeDistributionDef::Kind::constant ? p.size.radius
                         : p.size.kind == SizeDistributionDef::Kind::discrete
                             ? *std::min_element(p.size.radii.begin(), p.size.radii.end())
                             : p.size.min_radius;
    consider(p.material, r_min, norm(p.velocity) + std::sqrt(3.0) * p.velocity_jitter);
  }
  if (!std::isfinite(a.rayleigh_time)) {
    a.rayleigh_time = a.collision_time = 0;
    a.suggested_dt = def.dt;
    return a;
  }
  a.suggested_dt = std::min(0.2 * a.rayleigh_time, a.collision_time / 50);
  const double steps_per_collision = a.collision_time / def.dt;
  std::ostringstream s;
  if (def.dt > a.rayleigh_time || steps_per_collision < 10) a.unsafe = true;
  if (def.dt > 0.3 * a.rayleigh_time) {
    s << "dt = " << def.dt << " s is " << 100 * def.dt / a.rayleigh_time
      << " % of the Rayleigh time (usual: 10-30 %)";
    a.warnings.push_back(s.str());
    s.str("");
  }
  if (steps_per_collision < 20) {
    s << "a collision at " << speed << " m/s lasts only " << steps_per_collision
      << " steps (resolve it with 20-50)";
    a.warnings.push_back(s.str());
  }
  return a;
}

}  // namespace graintwin::sim
