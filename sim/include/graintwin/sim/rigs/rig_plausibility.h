// Plausibility of a rig's dimensions against each other and the material's particle size: a
// value off by a unit (drop_height_mm = 0.2 meant as 0.2 m, a fill of 0.1 mm, grains of 50 m)
// passes every range check but makes a run that measures nothing. These are warnings, not
// errors (an unusual rig may mean it): one line each, naming the file key, its value and the
// bound ("platform.drop_height_mm = 0.2 mm is below one particle diameter (5 mm) ...").
#pragma once

#include <string>
#include <vector>

#include "graintwin/sim/rigs/drop_rig.h"
#include "graintwin/sim/rigs/drum_rig.h"
#include "graintwin/sim/rigs/hopper_rig.h"
#include "graintwin/sim/rigs/incline_rig.h"
#include "graintwin/sim/rigs/material_set.h"
#include "graintwin/sim/rigs/slump_rig.h"

namespace graintwin::sim::rigs {

// Bench-test grains: a mean particle diameter outside [kPlausibleDiameterMin,
// kPlausibleDiameterMax] is reported for every rig.
inline constexpr double kPlausibleDiameterMin = 1e-5;  // m
inline constexpr double kPlausibleDiameterMax = 0.1;   // m

// Every rig: the mean particle diameter in the plausible range.
std::vector<std::string> particleSizeWarnings(const MaterialSet& material);
// The slump: tube I.D. at least 4 particle diameters, fill height at least 2.
std::vector<std::string> rigPlausibilityWarnings(const SlumpRigDef& rig,
                                                 const MaterialSet& material);
// The hopper: opening and hopper width at least 4 particle diameters, fill height at least 2,
// the drop to the platform at least one.
std::vector<std::string> rigPlausibilityWarnings(const HopperRigDef& rig,
                                                 const MaterialSet& material);
// The drum: diameter at least 4 particle diameters, depth at least 2.
std::vector<std::string> rigPlausibilityWarnings(const DrumRigDef& rig,
                                                 const MaterialSet& material);
// The single-particle rigs: the particle size only.
std::vector<std::string> rigPlausibilityWarnings(const DropRigDef& rig,
                                                 const MaterialSet& material);
std::vector<std::string> rigPlausibilityWarnings(const InclineRigDef& rig,
                                                 const MaterialSet& material);

}  // namespace graintwin::sim::rigs
