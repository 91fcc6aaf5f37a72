// Aligning two side-view pile profiles by their detected pile axes (the silhouette's centre of
// mass, core's silhouetteAxis) and putting them on one grid.
//
// Each profile is centred on its own axis; the simulation's is then linearly interpolated onto
// the experiment's x grid. The common support is the part of the experiment's grid inside both
// profiles' x ranges where at least one of the two has material (h > 1 um): empty floor on both
// sides would dilute an RMSE, material on one side only is a real difference.
#pragma once

#include <string>
#include <vector>

#include "graintwin/core/pile_profile.h"

namespace graintwin::compare {

struct ProfileAlignment {
  bool valid = false;                // false: no common support (see `note`)
  double experiment_axis = 0;        // m, axis in the experiment profile's own frame
  double simulation_axis = 0;        // m, axis in the simulation profile's own frame
  std::vector<double> x;             // m, common support, relative to the axes
  std::vector<double> h_experiment;  // m, at x
  std::vector<double> h_simulation;  // m, at x (interpolated)
  PileProfile experiment_centred;    // m, the whole experiment profile about its axis
  PileProfile simulation_centred;    // m, the whole simulation profile about its axis
  std::string note;
};

// Throws InputError when a profile has unequal x/h lengths or non-increasing x.
ProfileAlignment alignProfiles(const PileProfile& experiment, const PileProfile& simulation);

}  // namespace graintwin::compare
