// Observables as JSON with the keys and units of observables.md (mm and deg at this edge), and
// the profile CSV. A flank without a valid fit is written as null with a warning, never as 0.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "graintwin/core/pile_profile.h"
#include "graintwin/vision/drum.h"
#include "graintwin/vision/hopper.h"

namespace graintwin::vision {

nlohmann::json pileObservablesJson(const PileObservables& obs, const PileProfile& centred);
nlohmann::json drumObservablesJson(const DrumResult& drum);
nlohmann::json hopperObservablesJson(const HopperImageResult& hopper);
// "x_mm,h_mm" rows of a profile (m inside, mm in the file).
std::string profileCsv(const PileProfile& profile);

}  // namespace graintwin::vision
