#include "graintwin/compare/observables_io.h"

#include <cmath>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"

namespace graintwin::compare {
namespace {

using nlohmann::json;

[[noreturn]] void wrongType(const std::string& source, const std::string& key, const char* want,
                            const json& found) {
  GT_INPUT_ERROR((InputLocation{source, 0, 0, key}),
                 std::string("expected ") + want + ", found " + found.type_name());
}

// A number at `key` (scaled to SI); nullopt when absent or null.
std::optional<double> number(const json& j, const std::string& key, double factor,
                             const std::string& source, const std::string& path) {
  auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  if (!it->is_number()) wrongType(source, path + key, "a number", *it);
  return it->get<double>() * factor;
}

// `key` with an optional uncertainty sibling named `u_key`.
std::optional<Quantity> quantity(const json& j, const std::string& key, const std::string& u_key,
                                 double factor, const std::string& source,
                                 const std::string& path) {
  const auto v = number(j, key, factor, source, path);
  if (!v) return std::nullopt;
  return Quantity{*v, number(j, u_key, factor, source, path)};
}

std::vector<double> numbers(const json& j, const std::string& key, double factor,
                            const std::string& source, const std::string& path) {
  auto it = j.find(key);
  if (it == j.end() || !it->is_array())
    wrongType(source, path + key, "an array of numbers", it == j.end() ? json() : *it);
  std::vector<double> out;
  out.reserve(it->size());
  for (size_t i = 0; i < it->size(); ++i) {
    if (!(*it)[i].is_number())
      wrongType(source, path + key + "[" + std::to_string(i) + "]", "a number", (*it)[i]);
    out.push_back((*it)[i].get<double>() * factor);
  }
  return out;
}

// {a: [...], b: [...]} of equal lengths.
std::pair<std::vector<double>, std::vector<double>> pairOfArrays(const json& j,
                                                                 const std::string& a, double fa,
                                                                 const std::string& b, double fb,
                                                                 const std::string& source,
                                                                 const std::string& path) {
  if (!j.is_object()) wrongType(source, path, "an object", j);
  auto x = numbers(j, a, fa, source, path + ".");
  auto y = numbers(j, b, fb, source, path + ".");
  GT_REQUIRE_INPUT(x.size() == y.size(), (InputLocation{source, 0, 0, path}),
                   a + " and " + b + " have different lengths (" + std::to_string(x.size()) +
                       " and " + std::to_string(y.size()) + ")");
  return {std::move(x), std::move(y)};
}

// Flank angle with the fit's standard error from flank_fits.<side>.angle_stderr_deg.
std::optional<Quantity> flank(const json& j, const std::string& side, const std::string& source,
                              const std::string& path) {
  auto q = quantity(j, "angle_" + side + "_deg", "", units::deg, source, path);
  if (!q) return q;
  auto fits = j.find("flank_fits");
  if (fits != j.end() && fits->is_object() && fits->contains(side))
    q->uncertainty = number((*fits)[side], "angle_stderr_deg", units::deg, source,
                            path + "flank_fits." + side + ".");
  return q;
}

PileData pileAt(const json& j, const std::string& source, const std::string& path) {
  if (!j.is_object()) wrongType(source, path.empty() ? "(root)" : path, "an object", j);
  PileData d;
  d.pile_height =
      quantity(j, "pile_height_mm", "pile_height_uncertainty_mm", units::mm, source, path);
  d.base_diameter =
      quantity(j, "base_diameter_mm", "base_diameter_uncertainty_mm", units::mm, source, path);
  d.angle_left = flank(j, "left", source, path);
  d.angle_right = flank(j, "right", source, path);
  d.bulk_density =
      quantity(j, "bulk_density_kg_m3", "bulk_density_uncertainty_kg_m3", 1, source, path);
  if (auto it = j.find("column_failed"); it != j.end() && !it->is_null()) {
    if (!it->is_boolean()) wrongType(source, path + "column_failed", "true or false", *it);
    d.column_failed = it->get<bool>();
  }
  if (auto it = j.find("profile"); it != j.end() && !it->is_null()) {
    auto [x, h] = pairOfArrays(*it, "x_mm", units::mm, "h_mm", units::mm, source, path + "profile");
    d.profile = PileProfile{std::move(x), std::move(h)};
  }
  return d;
}

}  // namespace

PileData pileDataFromJson(const json& j, const std::string& source) {
  return pileAt(j, source, "");
}

HopperData hopperDataFromJson(const json& j, const std::string& source) {
  if (!j.is_object()) wrongType(source, "(root)", "an object", j);
  HopperData d;
  if (auto it = j.find("force_time"); it != j.end() && !it->is_null()) {
    auto [t, f] = pairOfArrays(*it, "time_s", 1, "value_N", 1, source, "force_time");
    d.force_time = TimeSeries{"force_time", "N", std::move(t), std::move(f)};
  }
  d.force_noise_sigma = number(j, "force_noise_sigma_N", 1, source, "");
  d.arrival_time = quantity(j, "arrival_time_s", "arrival_time_uncertainty_s", 1, source, "");
  d.discharged_mass =
      quantity(j, "discharged_mass_kg", "discharged_mass_uncertainty_kg", 1, source, "");
  d.discharge_time = quantity(j, "discharge_time_s", "discharge_time_uncertainty_s", 1, source, "");
  d.mass_flow_rate =
      quantity(j, "mass_flow_rate_kg_s", "mass_flow_rate_uncertainty_kg_s", 1, source, "");
  d.drained_angle =
      quantity(j, "drained_angle_deg", "drained_angle_stderr_deg", units::deg, source, "");
  d.drop_height = number(j, "drop_height_mm", units::mm, source, "");
  if (auto it = j.find("pile_below"); it != j.end() && !it->is_null())
    d.pile_below = pileAt(*it, source, "pile_below.");
  return d;
}

HopperData hopperDataFromDischarge(const signals::DischargeResult& r) {
  HopperData d;
  d.force_time = r.force_time;
  if (r.arrival.found) d.force_noise_sigma = r.arrival.noise_sigma;
  if (r.arrival_valid) d.arrival_time = Quantity{r.arrival_time, r.arrival_uncertainty};
  if (r.mass_valid) d.discharged_mass = Quantity{r.discharged_mass, r.discharged_mass_stderr};
  // The 5 % and 95 % crossings are each uncertain by about one sample.
  if (r.discharge_time_valid)
    d.discharge_time = Quantity{r.discharge_time, std::sqrt(2.0) * r.sample_interval};
  if (r.flow_valid) d.mass_flow_rate = Quantity{r.mass_flow_rate, r.mass_flow_rate_stderr};
  return d;
}

}  // namespace graintwin::compare
