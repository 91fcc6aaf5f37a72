#include "graintwin/core/pile_profile.h"

#include <algorithm>

#include "graintwin/core/error.h"

namespace graintwin {

double silhouetteAxis(const PileProfile& profile) {
  GT_ASSERT(profile.x.size() == profile.h.size());
  double area = 0, moment = 0;
  for (size_t i = 0; i < profile.size(); ++i) {
    const double h = std::max(0.0, profile.h[i]);
    area += h;
    moment += h * profile.x[i];
  }
  return area > 0 ? moment / area : 0.0;
}

PileProfile centredOnAxis(const PileProfile& profile) {
  const double axis = silhouetteAxis(profile);
  PileProfile out = profile;
  for (double& x : out.x) x -= axis;
  return out;
}

}  // namespace graintwin
