// The rotating drum's metrics (docs/compare.md, "Drum"), simulation against experiment:
//  - drum.surface_rmse: RMSE of h_sim - h_exp over the common x of the two free surfaces
//    (linear interpolation of the simulation's at the experiment's points), m;
//  - drum.dynamic_angle, drum.angle_upper_third, drum.angle_lower_third: differences, rad;
//  - drum.fill_fraction: difference of the occupied shares of the window, -;
//  - drum.area_disagreement: the share of the pixels inside the drum (on either side) whose
//    class (empty / material) differs, -; needs masks of equal size.
#pragma once

#include <vector>

#include "graintwin/compare/drum_data.h"
#include "graintwin/compare/metrics.h"
#include "graintwin/compare/tolerances.h"

namespace graintwin::compare {

// Appends the metrics both sides allow, in the order above.
void appendDrumMetrics(std::vector<Metric>& out, const DrumData& experiment,
                       const DrumData& simulation, const Tolerances& tolerances);

// The RMSE and the points compared (0 when the surfaces share no x).
struct SurfaceRmse {
  double rmse = 0;  // m
  size_t points = 0;
};
SurfaceRmse drumSurfaceRmse(const DrumData& experiment, const DrumData& simulation);

// The share of pixels, inside the drum on either side, whose classes differ; -1 when the masks
// differ in size or are empty.
double drumAreaDisagreement(const DrumPhaseMask& experiment, const DrumPhaseMask& simulation);

}  // namespace graintwin::compare
