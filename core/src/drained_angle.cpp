#include "graintwin/core/drained_angle.h"

#include <algorithm>

namespace graintwin {

DrainedAngle measureDrainedAngle(const PileProfile& surface, const FlankWindow& window) {
  DrainedAngle d;
  if (surface.empty()) {
    d.warnings.push_back("empty surface profile");
    return d;
  }
  const double top = *std::max_element(surface.h.begin(), surface.h.end());
  const double low = *std::min_element(surface.h.begin(), surface.h.end());
  d.crater_depth = top - low;
  PileProfile inverted = surface;
  for (double& h : inverted.h) h = top - h;
  const PileObservables obs = measurePile(inverted, window);
  d.left = obs.left;
  d.right = obs.right;
  d.axis_x = obs.axis_x;
  d.angle = obs.angle_of_repose;
  d.angle_stderr = obs.angle_fit_stderr;
  for (const std::string& w : obs.warnings) d.warnings.push_back("drained angle: " + w);
  return d;
}

}  // namespace graintwin
