// The CoR search of the drop test: the input restitution of the plate's interaction whose
// measured restitution (drop_test.h, the mean over the rig's orientations) equals a target, the
// lab's measured CoR. The measured CoR rises monotonically with the input CoR, so a bracketing
// root finder (bracket_root.h) on measured(e) - target over [search_low, search_high] finds it.
// Clumps dropped tilted convert part of the impact into rotation and lose energy in several
// contacts: their measured CoR lies below the input (the seed's 0.78 for a measured 0.55).
#pragma once

#include <string>
#include <vector>

#include "graintwin/sim/rigs/bracket_root.h"
#include "graintwin/sim/rigs/drop_test.h"

namespace graintwin::sim::rigs {

struct CorSearchResult {
  double target = 0;                    // -, the measured CoR to reproduce
  double input_restitution = 0;         // -, the input CoR found
  double measured = 0;                  // -, the mean measured CoR at it
  double measured_std = 0;              // -, over the orientations at it
  bool converged = false;               // |measured - target| <= tolerance
  std::vector<DropSeries> evaluations;  // every input CoR tried, in order
  std::vector<std::string> warnings;
};

// Searches with `target` (rig.target_restitution when <= 0). Throws InputError (naming
// search.target_restitution) when no target is given or it lies outside what the bracket's ends
// produce.
CorSearchResult searchInputRestitution(const DropRigDef& rig, const MaterialSet& m,
                                       double target = 0);

}  // namespace graintwin::sim::rigs
