#include "graintwin/sim/rigs/slump_report.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "../output/h5_util.h"
#include "profile_output.h"

namespace graintwin::sim::rigs {

namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;
constexpr double kToMm = 1e3;

struct Scalar {
  const char* key;
  double value;
  const char* unit;
};

std::vector<Scalar> scalars(const SlumpOutcome& o) {
  const PileObservables& p = o.pile.side;
  return {
      {"bulk_density_kg_m3", o.fill.density, "kg/m^3"},
      {"pile_height_mm", p.pile_height * kToMm, "mm"},
      {"base_diameter_mm", p.base_diameter * kToMm, "mm"},
      {"angle_left_deg", p.left.angle * kToDeg, "deg"},
      {"angle_right_deg", p.right.angle * kToDeg, "deg"},
      {"angle_of_repose_deg", p.angle_of_repose * kToDeg, "deg"},
      {"angle_fit_stderr_deg", p.angle_fit_stderr * kToDeg, "deg"},
      {"column_failed", o.column_failed ? 1.0 : 0.0, "-"},
      {"fill_height_mm", o.fill.fill_height * kToMm, "mm"},
  };
}

}  // namespace

nlohmann::json slumpObservablesJson(const SlumpOutcome& o, const SlumpScene& scene) {
  nlohmann::json j;
  for (const Scalar& s : scalars(o)) j[s.key] = s.value;
  j["column_failed"] = o.column_failed;
  j["profile"] = profileJson(o.pile.profile, "x_mm");
  j["profile_radial"] = profileJson(o.pile.radial, "r_mm");
  j["pile_axis_mm"] = {o.pile.side.axis_x * kToMm, o.pile.axis_y * kToMm};
  j["fill_mass_kg"] = o.fill.mass;
  j["fill_particles"] = scene.fill_count;
  j["cohesion_energy_density_used_j_m3"] = scene.cohesion_pp;
  j["release_time_s"] = o.release_time;
  j["fill_at_rest"] = o.fill_at_rest;
  j["slump_at_rest"] = o.slump_at_rest;
  j["flank_points"] = {o.pile.side.left.points, o.pile.side.right.points};
  std::vector<std::string> warnings = o.warnings;
  warnings.insert(warnings.end(), o.pile.side.warnings.begin(), o.pile.side.warnings.end());
  j["warnings"] = warnings;
  return j;
}

void writeSlumpObservablesH5(const std::string& path, const SlumpOutcome& o) {
  const h5::ObservablesFile out = h5::openObservables(path);
  const h5::Handle& obs = out.group;
  for (const Scalar& s : scalars(o)) h5::writeScalar(obs, s.key, s.value, s.unit);
  h5::Handle angle(H5Dopen2(obs, "angle_of_repose_deg", H5P_DEFAULT), H5Dclose);
  h5::writeAttr(angle, "stderr", o.pile.side.angle_fit_stderr * kToDeg);
  writeProfile(obs, "/observables", "profile", o.pile.profile);
  writeProfile(obs, "/observables", "profile_radial", o.pile.radial);
}

std::string slumpReportText(const SlumpOutcome& o) {
  std::ostringstream s;
  s.precision(4);
  for (const Scalar& v : scalars(o)) {
    s << "  " << v.key << " = ";
    if (std::string(v.key) == "column_failed")
      s << (o.column_failed ? "true" : "false");
    else
      s << v.value;
    s << "\n";
  }
  for (const auto& w : o.warnings) s << "  warning: " << w << "\n";
  for (const auto& w : o.pile.side.warnings) s << "  warning: " << w << "\n";
  return s.str();
}

}  // namespace graintwin::sim::rigs
