// Observables as JSON with the keys and units of observables.md (mm and deg at this edge), and
// the profile CSV. A flank without a valid fit is written as null with a warning, never as 0.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "graintwin/core/pile_profile.h"
#include "graintwin/vision/drum.h"
#include "graintwin/vision/hopper.h"

namespace graintwin::vision {

// Every x in it is in mm from the pile axis, along the base, positive to the right (the
// profile's x_mm and the flank fits' x_min_mm / x_max_mm alike).
nlohmann::json pileObservablesJson(const PileObservables& obs, const PileProfile& centred);
// The base line: row_px under the column `axis_u` (px), how it was found, its confidence, its two
// points (the toes, or the region's ends when given) and its tilt in the image.
nlohmann::json baseJson(const BaseEstimate& base, double axis_u);
nlohmann::json drumObservablesJson(const DrumResult& drum);
nlohmann::json hopperObservablesJson(const HopperImageResult& hopper);
// Every floating-point number in `j` rounded to 10 significant digits (its last bits of rounding
// noise gone), so the writer's shortest round-trip form is short.
void tidyNumbers(nlohmann::json& j);
// "x_mm,h_mm" rows of a profile (m inside, mm in the file).
std::string profileCsv(const PileProfile& profile);

}  // namespace graintwin::vision
