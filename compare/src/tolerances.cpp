#include "graintwin/compare/tolerances.h"

#include <cstdio>

#include "graintwin/core/units.h"

namespace graintwin::compare {
namespace {

// One TOML key: its name (unit in the name), the field, and the factor SI = value * factor.
struct Key {
  const char* name;
  double Tolerances::*field;
  double factor;
  const char* meaning;
};

constexpr Key kKeys[] = {
    {"profile_rmse_mm", &Tolerances::profile_rmse, units::mm,
     "profile RMSE over the common support"},
    {"profile_max_deviation_mm", &Tolerances::profile_max_deviation, units::mm,
     "largest |h_sim - h_exp| over the common support"},
    {"angle_deg", &Tolerances::angle, units::deg, "|angle_sim - angle_exp| per flank and drained"},
    {"pile_height_rel", &Tolerances::pile_height_rel, 1, "|H_sim - H_exp| / H_exp"},
    {"bulk_density_rel", &Tolerances::bulk_density_rel, 1, "|rho_sim - rho_exp| / rho_exp"},
    {"force_nrmse", &Tolerances::force_nrmse, 1, "force RMSE / experiment's force range"},
    {"mass_flow_rate_rel", &Tolerances::mass_flow_rate_rel, 1, "|W_sim - W_exp| / W_exp"},
    {"discharge_time_rel", &Tolerances::discharge_time_rel, 1, "|T_sim - T_exp| / T_exp"},
    {"discharged_mass_rel", &Tolerances::discharged_mass_rel, 1, "|m_sim - m_exp| / m_exp"},
    {"arrival_time_s", &Tolerances::arrival_time, units::s, "|t_arr,sim - t_arr,exp|"},
    {"drum_surface_rmse_mm", &Tolerances::drum_surface_rmse, units::mm,
     "drum free-surface RMSE over the common x"},
    {"drum_angle_deg", &Tolerances::drum_angle, units::deg,
     "|angle_sim - angle_exp|: drum dynamic angle, S-shape thirds"},
    {"drum_area_disagreement", &Tolerances::drum_area_disagreement, 1,
     "share of the drum's pixels that disagree; |fill share difference|"},
};

}  // namespace

Tolerances readTolerances(const ConfigTable& table) {
  Tolerances t;
  for (const Key& k : kKeys)
    t.*k.field = table.number(k.name, t.*k.field / k.factor, Range::positive()) * k.factor;
  return t;
}

Tolerances readTolerancesFile(const std::string& path) {
  const ConfigTable root = ConfigTable::fromFile(path);
  const Tolerances t = readTolerances(root.table("tolerances"));
  root.finish();
  return t;
}

std::vector<std::pair<std::string, double>> toleranceValues(const Tolerances& t) {
  std::vector<std::pair<std::string, double>> out;
  for (const Key& k : kKeys) out.emplace_back(k.name, t.*k.field / k.factor);
  return out;
}

std::string describeTolerances(const Tolerances& t) {
  std::string out;
  for (const Key& k : kKeys) {
    char line[160];
    std::snprintf(line, sizeof line, "%-26s = %-8g # %s\n", k.name, t.*k.field / k.factor,
                  k.meaning);
    out += line;
  }
  return out;
}

}  // namespace graintwin::compare
