#include "graintwin/sim/rigs/rig_plausibility.h"

#include <sstream>

namespace graintwin::sim::rigs {

namespace {

std::string mm(double metres) {
  std::ostringstream s;
  s.precision(4);
  s << metres * 1e3 << " mm";
  return s.str();
}

double meanDiameter(const MaterialSet& material) {
  return 2 * meanRadius(material.size);
}

// Adds a warning when `value` (m, the rig file's `key`) is below `diameters` mean particle
// diameters.
void atLeastDiameters(std::vector<std::string>& out, const std::string& key, double value,
                      double diameters, const MaterialSet& material) {
  const double d = meanDiameter(material);
  if (!(value < diameters * d)) return;
  std::ostringstream s;
  s << key << " = " << mm(value) << " is below ";
  if (diameters == 1)
    s << "one particle diameter (mean " << mm(d) << ")";
  else
    s << diameters << " particle diameters (" << mm(diameters * d) << "; mean diameter " << mm(d)
      << ")";
  s << ": implausible for this rig, a unit error? (plausibility check; the run goes on)";
  out.push_back(s.str());
}

}  // namespace

std::vector<std::string> particleSizeWarnings(const MaterialSet& material) {
  const double d = meanDiameter(material);
  if (d >= kPlausibleDiameterMin && d <= kPlausibleDiameterMax) return {};
  return {"mean particle diameter " + mm(d) + " (after particles.size_scale) is outside the " +
          mm(kPlausibleDiameterMin) + " to " + mm(kPlausibleDiameterMax) +
          " of bench-test grains: a unit error? (plausibility check; the run goes on)"};
}

std::vector<std::string> rigPlausibilityWarnings(const SlumpRigDef& rig,
                                                 const MaterialSet& material) {
  std::vector<std::string> out = particleSizeWarnings(material);
  atLeastDiameters(out, "tube.inner_diameter_mm", rig.tube_inner_diameter, 4, material);
  atLeastDiameters(out, "fill.height_mm", rig.fill_height, 2, material);
  return out;
}

std::vector<std::string> rigPlausibilityWarnings(const HopperRigDef& rig,
                                                 const MaterialSet& material) {
  std::vector<std::string> out = particleSizeWarnings(material);
  if (rig.shape == HopperShape::cylindrical) {
    atLeastDiameters(out, "hopper.inner_diameter_mm", rig.inner_diameter, 4, material);
  } else {
    atLeastDiameters(out, "hopper.width_mm", rig.width, 4, material);
    atLeastDiameters(out, "hopper.depth_mm", rig.depth, 4, material);
  }
  atLeastDiameters(out, "hopper.opening_diameter_mm", rig.opening_diameter, 4, material);
  atLeastDiameters(out, "fill.height_mm", rig.fill_height, 2, material);
  atLeastDiameters(out, "platform.drop_height_mm", rig.drop_height, 1, material);
  return out;
}

std::vector<std::string> rigPlausibilityWarnings(const DrumRigDef& rig,
                                                 const MaterialSet& material) {
  std::vector<std::string> out = particleSizeWarnings(material);
  atLeastDiameters(out, "drum.diameter_mm", rig.diameter, 4, material);
  atLeastDiameters(out, "drum.depth_mm", rig.depth, 2, material);
  return out;
}

std::vector<std::string> rigPlausibilityWarnings(const DropRigDef&, const MaterialSet& material) {
  return particleSizeWarnings(material);
}

std::vector<std::string> rigPlausibilityWarnings(const InclineRigDef&,
                                                 const MaterialSet& material) {
  return particleSizeWarnings(material);
}

}  // namespace graintwin::sim::rigs
