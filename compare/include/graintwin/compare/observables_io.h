// Filling a side's observables from what the other modules already write: the observables.md
// keys in JSON (summary.json of `graintwin sim`, `graintwin vision ...` output: mm, deg, s, kg)
// and core's discharge analysis of a platform force signal.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "graintwin/compare/observables.h"
#include "graintwin/core/discharge_analysis.h"

namespace graintwin::compare {

// Pile keys: pile_height_mm, base_diameter_mm, angle_left_deg, angle_right_deg (null = no
// valid fit), flank_fits.{left,right}.angle_stderr_deg, bulk_density_kg_m3 (with optional
// bulk_density_uncertainty_kg_m3), column_failed, profile {x_mm, h_mm}. Absent keys stay
// absent. A key of the wrong type is an InputError naming `source` and the key.
PileData pileDataFromJson(const nlohmann::json& j, const std::string& source);

// Hopper keys: force_time {time_s, value_N}, arrival_time_s, discharged_mass_kg,
// discharge_time_s, mass_flow_rate_kg_s, drained_angle_deg (+ drained_angle_stderr_deg), each
// with an optional "<key without unit>_uncertainty_<unit>" sibling, and pile_below (pile keys);
// also force_noise_sigma_N and drop_height_mm when present.
HopperData hopperDataFromJson(const nlohmann::json& j, const std::string& source);

// The hopper observables of core's discharge analysis, with its uncertainties (only the
// quantities the analysis marked valid).
HopperData hopperDataFromDischarge(const signals::DischargeResult& discharge);

}  // namespace graintwin::compare
