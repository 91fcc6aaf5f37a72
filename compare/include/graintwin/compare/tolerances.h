// Pass/fail tolerances of the comparison metrics, settable from TOML (docs/compare.md):
//
//   [tolerances]
//   discharge_time_rel = 0.15    # |t_sim - t_exp| / t_exp
//   angle_deg = 2.0              # per flank, and the drained angle
//
// Keys in the units their names carry; unknown keys and out-of-range values are refused with
// the file, line and key (core ConfigTable). A metric passes when |error| <= tolerance.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "graintwin/core/config.h"

namespace graintwin::compare {

struct Tolerances {
  double profile_rmse = 2e-3;              // m, profile RMSE over the common support
  double profile_max_deviation = 5e-3;     // m, largest |h_sim - h_exp| over the common support
  double angle = 0.0349065850398866;       // rad (2 deg), per flank angle and drained angle
  double pile_height_rel = 0.05;           // -, |H_sim - H_exp| / H_exp
  double bulk_density_rel = 0.05;          // -, |rho_sim - rho_exp| / rho_exp
  double force_nrmse = 0.05;               // -, force-time RMSE / experiment's force range
  double mass_flow_rate_rel = 0.10;        // -, |W_sim - W_exp| / W_exp
  double discharge_time_rel = 0.15;        // -, |T_sim - T_exp| / T_exp
  double discharged_mass_rel = 0.05;       // -, |m_sim - m_exp| / m_exp
  double arrival_time = 0.01;              // s, |t_arr,sim - t_arr,exp|, each after its own gate
                                           // opening
  double drum_surface_rmse = 1e-3;         // m, drum free-surface RMSE
  double drum_angle = 0.0174532925199433;  // rad (1 deg), drum dynamic angle and S-shape thirds
  double drum_area_disagreement = 0.05;    // -, share of drum pixels that disagree; fill share
};

// Reads the keys of `table` (the [tolerances] table, or any table holding them); absent keys
// keep the defaults. Does not call finish(): the caller owns the root.
Tolerances readTolerances(const ConfigTable& table);

// A TOML file whose only table is [tolerances]; finish() refuses anything else.
Tolerances readTolerancesFile(const std::string& path);

// (TOML key, value in the key's unit) for every tolerance, in the order of the docs.
std::vector<std::pair<std::string, double>> toleranceValues(const Tolerances& tolerances);

// The TOML keys, their units and defaults, one line each (for docs and --help).
std::string describeTolerances(const Tolerances& tolerances = {});

}  // namespace graintwin::compare
