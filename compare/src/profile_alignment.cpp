#include "graintwin/compare/profile_alignment.h"

#include <algorithm>

#include "graintwin/compare/resample.h"
#include "graintwin/core/error.h"

namespace graintwin::compare {
namespace {

constexpr double kNoMaterial = 1e-6;  // m: heights up to 1 um are bare floor (rounding)

void checkProfile(const PileProfile& p, const char* side) {
  const InputLocation where{"", 0, 0, std::string(side) + ".profile"};
  GT_REQUIRE_INPUT(p.x.size() == p.h.size(), where,
                   "x and h have different lengths (" + std::to_string(p.x.size()) + " and " +
                       std::to_string(p.h.size()) + ")");
  GT_REQUIRE_INPUT(p.size() >= 2, where, "fewer than 2 points");
  for (size_t i = 1; i < p.size(); ++i)
    GT_REQUIRE_INPUT(p.x[i] > p.x[i - 1], where,
                     "x not strictly increasing at point " + std::to_string(i));
}

// The profile as a series in x, for the interpolation of resample.h.
TimeSeries asSeries(const PileProfile& p) {
  return TimeSeries{"profile", "m", p.x, p.h};
}

}  // namespace

ProfileAlignment alignProfiles(const PileProfile& experiment, const PileProfile& simulation) {
  checkProfile(experiment, "experiment");
  checkProfile(simulation, "simulation");
  ProfileAlignment a;
  a.experiment_axis = silhouetteAxis(experiment);
  a.simulation_axis = silhouetteAxis(simulation);
  a.experiment_centred = centredOnAxis(experiment);
  a.simulation_centred = centredOnAxis(simulation);
  const TimeSeries sim = asSeries(a.simulation_centred);
  const PileProfile& e = a.experiment_centred;
  // Grid ends that differ by rounding only (the axes are computed) count as inside.
  const double eps = 1e-6 * (sim.time.back() - sim.time.front()) / static_cast<double>(sim.size());
  for (size_t i = 0; i < e.size(); ++i) {
    const double x = e.x[i];
    const auto hs = interpolateAt(sim, std::abs(x - sim.time.front()) < eps  ? sim.time.front()
                                       : std::abs(x - sim.time.back()) < eps ? sim.time.back()
                                                                             : x);
    if (!hs || (e.h[i] <= kNoMaterial && *hs <= kNoMaterial)) continue;
    a.x.push_back(e.x[i]);
    a.h_experiment.push_back(e.h[i]);
    a.h_simulation.push_back(*hs);
  }
  a.valid = !a.x.empty();
  if (!a.valid) a.note = "the profiles share no x range with material on either side";
  return a;
}

}  // namespace graintwin::compare
