// A slump rig run that keeps the particle states the twin renders: the fill at the release
// (the column at rest) and the states at requested times after the release, plus the final
// state. Progress goes to a callback (the app prints it).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/rigs/slump_run.h"
#include "graintwin/twin/render_view.h"

namespace graintwin::twin {

// Progress of a long run: phase ("fill", "slump"), the simulated time it began [s], simulated
// time [s], steps so far, and the simulated time the phase aims for [s] (its share done is
// (time - start) / (aim - start)).
using RunProgress = std::function<void(const std::string& phase, double start, double time,
                                       long long steps, double aim)>;

// Told each warning known before a run starts (the inputs' plausibility, the recording's
// fallbacks), as soon as it is known.
using WarningSink = std::function<void(const std::string& warning)>;

struct SlumpCapture {
  sim::rigs::SlumpScene scene;
  sim::rigs::SlumpOutcome outcome;  // the rig's own measurements (SI)
  SphereFrame release;              // the state at the release (time_after_release 0)
  std::vector<SphereFrame> frames;  // one per requested time (clamped to the end: the
                                    //   final state once the pile is at rest)
  SphereFrame final_state;          // at the end of the run
};

// Runs `inputs` and captures the states `times_after_release` [s] (increasing; each taken at
// the first progress point at or after it, every `every` steps).
SlumpCapture runSlumpCapture(const sim::rigs::SlumpInputs& inputs,
                             const std::vector<double>& times_after_release,
                             const RunProgress& progress = {}, long long every = 10);

}  // namespace graintwin::twin
