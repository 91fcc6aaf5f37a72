// The drained angle of repose (observables.md, "Hopper discharge"): the material left on a
// flat-bottomed hopper's base slopes down from the walls to the opening, a crater. The surface
// profile is turned upside down (h' = h_max - h) and measured with measurePile, so the crater's
// flanks get the same window fit as a pile's. The same for images (vision) and simulations.
#pragma once

#include <string>
#include <vector>

#include "graintwin/core/pile_profile.h"

namespace graintwin {

struct DrainedAngle {
  double angle = 0;                   // rad, mean of the two flank angles of the crater
  double angle_stderr = 0;            // rad, combined standard error
  FlankFit left, right;               // fits on the inverted profile (crater flanks), angles in rad
  double crater_depth = 0;            // m, highest material minus lowest point of the surface
  double axis_x = 0;                  // m, crater axis in the profile's frame
  std::vector<std::string> warnings;  // from the crater fit (measurePile)
};

// `surface`: material height above the base against horizontal position across the hopper.
DrainedAngle measureDrainedAngle(const PileProfile& surface, const FlankWindow& window = {});

}  // namespace graintwin
