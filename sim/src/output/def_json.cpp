#include "graintwin/sim/output/def_json.h"

#include <numbers>

namespace graintwin::sim {

namespace {

using nlohmann::json;
using sim::toJson;  // the public overloads, alongside the private ones below

const char* kindName(SizeDistributionDef::Kind kind) {
  using Kind = SizeDistributionDef::Kind;
  switch (kind) {
    case Kind::constant:
      return "constant";
    case Kind::discrete:
      return "discrete";
    case Kind::uniform:
      return "uniform";
    case Kind::lognormal:
      return "lognormal";
    case Kind::normal:
      return "normal";
  }
  return "?";
}

const char* wallTypeName(WallType type) {
  switch (type) {
    case WallType::plane:
      return "plane";
    case WallType::disk:
      return "disk";
    case WallType::annulus:
      return "annulus";
    case WallType::cylinder:
      return "cylinder";
  }
  return "?";
}

json toJson(const MotionSegmentDef& m) {
  return {{"start_s", m.start},
          {"end_s", m.end},
          {"velocity_m_s", toJson(m.velocity)},
          {"angular_velocity_rad_s", toJson(m.angular_velocity)},
          {"pivot_m", toJson(m.pivot)}};
}

json toJson(const SphereDef& s) {
  return {{"material", s.material},
          {"position_m", toJson(s.position)},
          {"radius_m", s.radius},
          {"velocity_m_s", toJson(s.velocity)},
          {"angular_velocity_rad_s", toJson(s.angular_velocity)},
          {"frozen", s.frozen}};
}

json toJson(const ClumpShapeDef& c) {
  json members = json::array();
  for (const auto& m : c.members)
    members.push_back({{"center_m", toJson(m.center)}, {"radius_m", m.radius}});
  return {{"name", c.name}, {"scale", c.scale}, {"sphere", members}};
}

json toJson(const PourDef& p) {
  return {{"material", p.material},
          {"shape", p.shape},
          {"count", p.count},
          {"size", toJson(p.size)},
          {"region", p.region == PourRegion::box ? "box" : "cylinder"},
          {"region_min_m", toJson(p.region_min)},
          {"region_max_m", toJson(p.region_max)},
          {"center_m", toJson(p.center)},
          {"radius_m", p.radius},
          {"height_m", p.height},
          {"rate_per_s", p.rate},
          {"start_s", p.start},
          {"interval_s", p.interval},
          {"velocity_m_s", toJson(p.velocity)},
          {"velocity_jitter_m_s", p.velocity_jitter},
          {"attempts", p.attempts}};
}

json toJson(const LatticeFillDef& f) {
  return {{"material", f.material},
          {"shape", f.shape},
          {"count", f.count},
          {"size", toJson(f.size)},
          {"region_min_m", toJson(f.region_min)},
          {"region_max_m", toJson(f.region_max)},
          {"spacing_factor", f.spacing_factor},
          {"velocity_m_s", toJson(f.velocity)},
          {"velocity_jitter_m_s", f.velocity_jitter}};
}

json simulationSection(const SimulationDef& d) {
  return {
      {"dt_s", d.dt},
      {"end_time_s", d.end_time},
      {"gravity_m_s2", toJson(d.gravity)},
      {"domain_min_m", toJson(d.domain_min)},
      {"domain_max_m", toJson(d.domain_max)},
      {"skin_m", d.skin},
      {"threads", d.threads},
      {"seed", d.seed},
      {"rolling_model", std::string(rollingModelName(d.rolling_model))},
      {"cohesion_model", std::string(cohesionModelName(d.cohesion_model))},
      {"snapshot_interval_s", d.snapshot_interval},
      {"wall_record_interval_s", d.wall_record_interval},
      {"wall_force_sampling", d.wall_force_sampling == WallForceSampling::mean ? "mean" : "sample"},
      {"max_speed_m_s", d.max_speed},
      {"expected_impact_speed_m_s", d.expected_impact_speed},
      {"allow_unsafe_dt", d.allow_unsafe_dt},
      {"rest_kinetic_energy_j", d.rest_kinetic_energy},
      {"rest_min_time_s", d.rest_min_time}};
}

template <class T>
json array(const std::vector<T>& items) {
  json a = json::array();
  for (const auto& item : items) a.push_back(toJson(item));
  return a;
}

}  // namespace

json toJson(const Vec3& v) {
  return json::array({v.x, v.y, v.z});
}

json toJson(const MaterialDef& m) {
  return {{"name", m.name},
          {"youngs_modulus_pa", m.youngs_modulus},
          {"poisson_ratio", m.poisson_ratio},
          {"density_kg_m3", m.density}};
}

json toJson(const InteractionDef& i) {
  return {{"materials", json::array({i.material_a, i.material_b})},
          {"static_friction", i.static_friction},
          {"rolling_friction", i.rolling_friction},
          {"restitution", i.restitution},
          {"rolling_damping", i.rolling_damping},
          {"limit_normal_force", i.limit_normal_force},
          {"cohesion_energy_density_j_m3", i.cohesion_energy_density},
          {"surface_tension_n_m", i.surface_tension},
          {"contact_angle_deg", i.contact_angle * 180.0 / std::numbers::pi},
          {"bridge_volume_m3", i.bridge_volume},
          {"moisture_content_wb", i.moisture_content},
          {"liquid_density_kg_m3", i.liquid_density},
          {"bridges_per_particle", i.bridges_per_particle}};
}

json toJson(const SizeDistributionDef& s) {
  return {{"distribution", kindName(s.kind)},
          {"basis", s.basis == SizeDistributionDef::Basis::mass ? "mass" : "number"},
          {"radius_m", s.radius},
          {"radii_m", s.radii},
          {"fractions", s.fractions},
          {"min_radius_m", s.min_radius},
          {"max_radius_m", s.max_radius},
          {"median_radius_m", s.median_radius},
          {"sigma", s.sigma},
          {"mean_radius_m", s.mean_radius},
          {"std_radius_m", s.std_radius}};
}

json toJson(const WallDef& w) {
  json j = {{"name", w.name},
            {"material", w.material},
            {"type", wallTypeName(w.type)},
            {"point_m", toJson(w.point)},
            {"radius_m", w.radius},
            {"inner_radius_m", w.inner_radius},
            {"length_m", w.length},
            {"inside", w.inside},
            {"motion", array(w.motion)}};
  j[w.type == WallType::cylinder ? "axis" : "normal"] = toJson(w.normal);  // as in the config
  return j;
}

json toJson(const MeshWallDef& m) {
  const size_t vertices = m.mesh ? m.mesh->vertices().size() : 0;
  const size_t triangles = m.mesh ? m.mesh->triangles().size() : 0;
  const Quaternion& q = m.orientation;
  return {{"name", m.name},
          {"material", m.material},
          {"file", m.source},
          {"vertices", vertices},
          {"triangles", triangles},
          {"translation_m", toJson(m.translation)},
          {"orientation_wxyz", json::array({q.w, q.x, q.y, q.z})},
          {"motion", array(m.motion)}};
}

json toJson(const SimulationDef& d) {
  return {{"simulation", simulationSection(d)},
          {"material", array(d.materials)},
          {"shape", array(d.shapes)},
          {"interaction", array(d.interactions)},
          {"sphere", array(d.spheres)},
          {"fill", array(d.fills)},
          {"pour", array(d.pours)},
          {"wall", array(d.walls)},
          {"mesh", array(d.meshes)}};
}

}  // namespace graintwin::sim
