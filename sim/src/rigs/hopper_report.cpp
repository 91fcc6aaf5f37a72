#include "graintwin/sim/rigs/hopper_report.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "../output/h5_util.h"
#include "profile_output.h"

namespace graintwin::sim::rigs {

namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;
constexpr double kToMm = 1e3;

struct Scalar {
  const char* key;
  std::optional<double> value;  // nullopt: not measured (null in JSON, absent in HDF5)
  const char* unit;
  std::optional<double> uncertainty;
  const char* uncertainty_key;
};

std::optional<double> when(bool valid, double v) {
  return valid ? std::optional(v) : std::nullopt;
}

std::vector<Scalar> scalars(const HopperOutcome& o) {
  const signals::DischargeResult& d = o.discharge;
  const bool drained = o.drained.left.valid && o.drained.right.valid;
  return {
      {"arrival_time_s", when(d.arrival_valid, d.arrival_time), "s",
       when(d.arrival_valid, d.arrival_uncertainty), "arrival_time_uncertainty_s"},
      {"discharged_mass_kg", when(d.mass_valid, d.discharged_mass), "kg",
       when(d.mass_valid, d.discharged_mass_stderr), "discharged_mass_uncertainty_kg"},
      {"discharge_time_s", when(d.discharge_time_valid, d.discharge_time), "s", {}, ""},
      {"mass_flow_rate_kg_s", when(d.flow_valid, d.mass_flow_rate), "kg/s",
       when(d.flow_valid, d.mass_flow_rate_stderr), "mass_flow_rate_uncertainty_kg_s"},
      {"drained_angle_deg", when(drained, o.drained.angle * kToDeg), "deg",
       when(drained, o.drained.angle_stderr * kToDeg), "drained_angle_stderr_deg"},
      {"bulk_density_kg_m3", o.fill.density, "kg/m^3", {}, ""},
      {"fill_height_mm", o.fill.fill_height * kToMm, "mm", {}, ""},
  };
}

nlohmann::json angleOrNull(const FlankFit& f) {
  return f.valid ? nlohmann::json(f.angle * kToDeg) : nlohmann::json(nullptr);
}

nlohmann::json pileBelowJson(const PileMeasurement& m) {
  const PileObservables& p = m.side;
  nlohmann::json j;
  j["pile_height_mm"] = p.pile_height * kToMm;
  j["base_diameter_mm"] = p.base_diameter * kToMm;
  j["angle_left_deg"] = angleOrNull(p.left);
  j["angle_right_deg"] = angleOrNull(p.right);
  j["angle_of_repose_deg"] = p.angle_of_repose * kToDeg;
  j["angle_fit_stderr_deg"] = p.angle_fit_stderr * kToDeg;
  j["flank_fits"] = {{"left", {{"angle_stderr_deg", p.left.angle_stderr * kToDeg}}},
                     {"right", {{"angle_stderr_deg", p.right.angle_stderr * kToDeg}}}};
  j["profile"] = profileJson(m.profile, "x_mm");
  j["profile_radial"] = profileJson(m.radial, "r_mm");
  j["pile_axis_mm"] = {p.axis_x * kToMm, m.axis_y * kToMm};
  j["warnings"] = p.warnings;
  return j;
}

nlohmann::json massJson(const MassAccount& a) {
  return {{"filled", a.filled},
          {"in_hopper", a.in_hopper},
          {"on_platform", a.on_platform},
          {"lost", a.lost},
          {"in_flight", a.in_flight},
          {"filled_kg", a.filled_kg},
          {"in_hopper_kg", a.in_hopper_kg},
          {"on_platform_kg", a.on_platform_kg},
          {"lost_kg", a.lost_kg},
          {"in_flight_kg", a.in_flight_kg}};
}

void writeForceTime(hid_t obs, const HopperOutcome& o) {
  h5::Handle g = h5::createGroup(obs, "force_time", "/observables/force_time");
  h5::writeAttr(g, "kind", std::string("time_series"));
  h5::writeAttr(g, "origin", std::string("gate opening"));
  h5::writeAttr(g, "tare", std::string("none (simulated platform, no offset)"));
  h5::writeAttr(g, "sample_interval_s", o.discharge.sample_interval);
  h5::writeDoubles(g, "time", o.force_time.time, "s");
  h5::writeDoubles(g, "value", o.force_time.value, "N");
}

void writePileBelow(hid_t obs, const PileMeasurement& m) {
  h5::Handle g = h5::createGroup(obs, "pile_below", "/observables/pile_below");
  const PileObservables& p = m.side;
  h5::writeScalar(g, "pile_height_mm", p.pile_height * kToMm, "mm");
  h5::writeScalar(g, "base_diameter_mm", p.base_diameter * kToMm, "mm");
  h5::writeScalar(g, "angle_left_deg", p.left.angle * kToDeg, "deg");
  h5::writeScalar(g, "angle_right_deg", p.right.angle * kToDeg, "deg");
  h5::writeScalar(g, "angle_of_repose_deg", p.angle_of_repose * kToDeg, "deg");
  h5::writeScalar(g, "angle_fit_stderr_deg", p.angle_fit_stderr * kToDeg, "deg");
  writeProfile(g, "/observables/pile_below", "profile", m.profile);
  writeProfile(g, "/observables/pile_below", "profile_radial", m.radial);
}

}  // namespace

nlohmann::json hopperObservablesJson(const HopperOutcome& o, const HopperScene& scene) {
  nlohmann::json j;
  for (const Scalar& s : scalars(o)) {
    j[s.key] = s.value ? nlohmann::json(*s.value) : nlohmann::json(nullptr);
    if (s.uncertainty_key[0] != 0)
      j[s.uncertainty_key] =
          s.uncertainty ? nlohmann::json(*s.uncertainty) : nlohmann::json(nullptr);
  }
  j["force_time"] = {{"time_s", o.force_time.time}, {"value_N", o.force_time.value}};
  const signals::DischargeResult& d = o.discharge;
  j["force_noise_sigma_N"] = d.arrival.noise_sigma;
  j["drop_height_mm"] = scene.base_z * kToMm;
  j["discharge_time_window_s"] = {d.time_5, d.time_95};
  j["mass_flow_rate_fit_window_s"] = {d.flow_fit_start, d.flow_fit_end};
  j["discharged_mass_window_s"] = {d.settle_window_start, d.settle_window_end};
  j["drained_angle_flank_deg"] = {angleOrNull(o.drained.left), angleOrNull(o.drained.right)};
  j["hopper_surface"] = profileJson(o.hopper_surface, "x_mm");
  j["pile_below"] = pileBelowJson(o.pile_below);
  j["mass"] = massJson(o.mass);
  j["fill_mass_kg"] = o.fill.mass;
  j["fill_particles"] = scene.fill_count;
  j["cohesion_energy_density_used_j_m3"] = scene.cohesion_pp;
  j["gate_open_time_s"] = o.gate_time;
  j["gate_first_gap_s"] = o.gate.first_gap;
  j["gate_fully_open_s"] = o.gate.fully_open;
  j["last_exit_time_s"] = o.last_exit_time;
  j["fill_at_rest"] = o.fill_at_rest;
  j["discharge_ended"] = o.discharge_ended;
  std::vector<std::string> warnings = o.warnings;
  for (const auto& w : d.warnings) warnings.push_back("force_time: " + w);
  for (const auto& w : o.drained.warnings) warnings.push_back(w);
  for (const auto& w : o.pile_below.side.warnings) warnings.push_back("pile_below: " + w);
  j["warnings"] = warnings;
  return j;
}

void writeHopperObservablesH5(const std::string& path, const HopperOutcome& o) {
  const h5::ObservablesFile out = h5::openObservables(path);
  const h5::Handle& obs = out.group;
  for (const Scalar& s : scalars(o)) {
    if (!s.value) continue;
    h5::writeScalar(obs, s.key, *s.value, s.unit);
    if (!s.uncertainty) continue;
    h5::Handle ds(H5Dopen2(obs, s.key, H5P_DEFAULT), H5Dclose);
    h5::writeAttr(ds, "uncertainty", *s.uncertainty);
  }
  writeForceTime(obs, o);
  writeProfile(obs, "/observables", "hopper_surface", o.hopper_surface);
  writePileBelow(obs, o.pile_below);
}

std::string hopperReportText(const HopperOutcome& o) {
  std::ostringstream s;
  s.precision(4);
  for (const Scalar& v : scalars(o)) {
    s << "  " << v.key << " = ";
    if (v.value)
      s << *v.value;
    else
      s << "(not measured)";
    if (v.uncertainty) s << " +- " << *v.uncertainty;
    s << "\n";
  }
  const PileObservables& p = o.pile_below.side;
  s << "  pile_below: angle_of_repose_deg = " << p.angle_of_repose * kToDeg
    << ", pile_height_mm = " << p.pile_height * kToMm
    << ", base_diameter_mm = " << p.base_diameter * kToMm << "\n";
  const MassAccount& m = o.mass;
  s << "  mass: filled " << m.filled << " (" << m.filled_kg << " kg), in hopper " << m.in_hopper
    << " (" << m.in_hopper_kg << " kg), on platform " << m.on_platform << " (" << m.on_platform_kg
    << " kg), lost " << m.lost << " (" << m.lost_kg << " kg), in flight " << m.in_flight << "\n";
  for (const auto& w : o.warnings) s << "  warning: " << w << "\n";
  for (const auto& w : o.discharge.warnings) s << "  warning: force_time: " << w << "\n";
  for (const auto& w : o.drained.warnings) s << "  warning: " << w << "\n";
  return s.str();
}

}  // namespace graintwin::sim::rigs
