#include "graintwin/sim/rigs/small_rig_observables.h"

#include <numbers>

namespace graintwin::sim::rigs {

namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;

nlohmann::json dropJson(const DropMeasurement& d) {
  return {{"impact_speed_m_s", d.impact_speed},
          {"rebound_speed_m_s", d.rebound_speed},
          {"restitution", d.restitution},
          {"speed_restitution", d.speed_restitution},
          {"vertical_restitution", d.vertical_restitution},
          {"rebound_spin_rad_s", d.rebound_spin},
          {"contact_spells", d.contact_spells},
          {"contact_duration_s", d.contact_duration},
          {"complete", d.complete}};
}

nlohmann::json particleJson(const DropRigDef& rig, const MaterialSet& m) {
  return {{"particle_shape", rig.particle.shape},
          {"particle_diameter_mm", 2e3 * pickedRadius(rig.particle, m)},
          {"plate", rig.plate == SurfaceKind::particle ? "particle" : "boundary"},
          {"measure", rig.vertical ? "vertical" : "speed"},
          {"drop_height_mm", rig.height * 1e3}};
}

TimeSeries renamed(TimeSeries t, const std::string& name, const std::string& unit) {
  t.name = name;
  t.unit = unit;
  return t;
}

TimeSeries scaled(TimeSeries t, double factor) {
  for (double& v : t.value) v *= factor;
  return t;
}

}  // namespace

RigObservables dropObservables(const DropRigDef& rig, const MaterialSet& m, const DropSeries& d) {
  RigObservables o;
  o.scalars = {{"restitution", d.restitution, "-"},
               {"restitution_std", d.restitution_std, "-"},
               {"input_restitution", d.input_restitution, "-"}};
  o.extra = particleJson(rig, m);
  o.extra["drops"] = nlohmann::json::array();
  for (size_t k = 0; k < d.drops.size(); ++k) {
    o.extra["drops"].push_back(dropJson(d.drops[k]));
    const std::string n = std::to_string(k + 1);
    o.series.push_back(renamed(d.drops[k].height, "drop_" + n + "_height", "m"));
    o.series.push_back(renamed(d.drops[k].speed, "drop_" + n + "_speed", "m/s"));
  }
  o.warnings = d.warnings;
  return o;
}

RigObservables corSearchObservables(const DropRigDef& rig, const MaterialSet& m,
                                    const CorSearchResult& r) {
  RigObservables o;
  o.scalars = {{"input_restitution", r.input_restitution, "-"},
               {"restitution", r.measured, "-"},
               {"restitution_std", r.measured_std, "-"},
               {"target_restitution", r.target, "-"},
               {"converged", r.converged ? 1.0 : 0.0, "-", false}};
  o.extra = particleJson(rig, m);
  o.extra["converged"] = r.converged;
  o.extra["evaluations"] = nlohmann::json::array();
  for (const DropSeries& d : r.evaluations)
    o.extra["evaluations"].push_back({{"input_restitution", d.input_restitution},
                                      {"restitution", d.restitution},
                                      {"restitution_std", d.restitution_std}});
  o.warnings = r.warnings;
  return o;
}

RigObservables inclineObservables(const InclineRigDef& rig, const InclineMeasurement& r) {
  RigObservables o;
  o.scalars = {{"slip_angle_deg", r.slipped ? r.slip_angle * kToDeg : 0.0, "deg"},
               {"static_friction_from_slip", r.friction, "-"},
               {"input_static_friction", r.input_friction, "-"},
               {"slipped", r.slipped ? 1.0 : 0.0, "-", false}};
  o.extra = {{"slipped", r.slipped},
             {"slip_time_s", r.slip_time},
             {"particle_shape", rig.particle.shape},
             {"plane", rig.plane == SurfaceKind::particle ? "particle" : "boundary"},
             {"tilt_rate_deg_s", rig.tilt_rate * kToDeg}};
  if (!r.slipped) o.extra["slip_angle_deg"] = nullptr;
  o.series = {renamed(scaled(r.tilt, kToDeg), "tilt", "deg"),
              renamed(r.displacement, "displacement", "m")};
  o.warnings = r.warnings;
  return o;
}

RigObservables drumObservables(const DrumRigDef& rig, const DrumScene& scene,
                               const DrumMeasurement& r) {
  RigObservables o;
  o.scalars = {{"dynamic_angle_deg", r.dynamic_angle * kToDeg, "deg"},
               {"dynamic_angle_std_deg", r.dynamic_angle_std * kToDeg, "deg"},
               {"dynamic_angle_stderr_deg", r.fit_stderr * kToDeg, "deg"},
               {"samples", static_cast<double>(r.samples), "-", false}};
  PileProfile surface;
  surface.x = r.surface.x;
  surface.h = r.surface.h;
  o.profiles = {{"free_surface", surface}};
  o.series = {renamed(scaled(r.angle, kToDeg), "dynamic_angle", "deg")};
  o.extra = {
      {"surface_rises_to", r.rises_to_right ? "right" : "left"},
      {"fit", {{"x_min_mm", r.surface.fit_x_min * 1e3}, {"x_max_mm", r.surface.fit_x_max * 1e3}}},
      {"time_averaged_surface_angle_deg", r.surface.angle * kToDeg},
      {"rpm", rig.rpm},
      {"fill_particles", scene.fill_count},
      {"fill_mass_kg", scene.fill_mass},
      {"rotation_start_s", r.rotation_start},
      {"cohesion_energy_density_used_j_m3", scene.cohesion_pp}};
  o.warnings = r.warnings;
  return o;
}

}  // namespace graintwin::sim::rigs
