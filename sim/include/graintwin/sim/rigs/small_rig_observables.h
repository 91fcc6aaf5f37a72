// The observables of the drop test, the CoR search, the inclined plane and the rotating drum
// (keys of shared/reference/observables.md: restitution, slip_angle_deg, dynamic_angle_deg,
// free_surface) with the facts of each run, in rig_observables.h's form.
#pragma once

#include "graintwin/sim/rigs/cor_search.h"
#include "graintwin/sim/rigs/drop_test.h"
#include "graintwin/sim/rigs/drum_run.h"
#include "graintwin/sim/rigs/incline_test.h"
#include "graintwin/sim/rigs/rig_observables.h"

namespace graintwin::sim::rigs {

RigObservables dropObservables(const DropRigDef& rig, const MaterialSet& m, const DropSeries& d);
RigObservables corSearchObservables(const DropRigDef& rig, const MaterialSet& m,
                                    const CorSearchResult& r);
RigObservables inclineObservables(const InclineRigDef& rig, const InclineMeasurement& r);
RigObservables drumObservables(const DrumRigDef& rig, const DrumScene& scene,
                               const DrumMeasurement& r);

}  // namespace graintwin::sim::rigs
