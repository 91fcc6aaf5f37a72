#include "graintwin/compare/observables.h"

namespace graintwin::compare {
namespace {

std::optional<Quantity> flankAngle(const FlankFit& f) {
  if (!f.valid) return std::nullopt;
  return Quantity{f.angle, f.angle_stderr};
}

}  // namespace

PileData pileDataFromProfile(const PileProfile& profile, const FlankWindow& window) {
  const PileObservables o = measurePile(profile, window);
  PileData d;
  d.profile = profile;
  d.pile_height = Quantity{o.pile_height, std::nullopt};
  d.base_diameter = Quantity{o.base_diameter, std::nullopt};
  d.angle_left = flankAngle(o.left);
  d.angle_right = flankAngle(o.right);
  return d;
}

}  // namespace graintwin::compare
