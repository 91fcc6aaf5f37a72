// The outputs of a drop test, CoR search, inclined plane or drum run: OUTDIR/summary.json (the
// run summary, the inputs and the observables at the top level), OUTDIR/result.h5 (snapshots,
// wall forces, /observables), OUTDIR/walls.csv, and the printed summary.
#pragma once

#include <string>

#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/rigs/rig_observables.h"
#include "graintwin/sim/simulation.h"
#include "rig_command.h"
#include "rig_outputs.h"

namespace graintwin::app {

struct SmallRigRun {
  const RigRunOptions* options = nullptr;
  const sim::rigs::RigSources* sources = nullptr;
  std::string kind;  // summary.json "kind": rig_drop, rig_incline, rig_drum, cor_search
  std::string rig_name, material_name;
  const sim::Simulation* state = nullptr;          // the final state (the last drop)
  const sim::SimulationDef* definition = nullptr;  // for result.h5 (with the wall motions)
  SnapshotRecorder* recorder = nullptr;            // the final state is offered, forced
  double wall_time = 0;                            // s
  const sim::rigs::RigObservables* observables = nullptr;
  std::string message;  // how the run ended
  std::int64_t resumed_from_step = -1;  // the checkpoint's step of a resumed run; -1: not resumed
};

void writeSmallRigOutputs(const SmallRigRun& run);

}  // namespace graintwin::app
