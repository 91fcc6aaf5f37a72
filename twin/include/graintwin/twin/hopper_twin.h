// The hopper side of the twin: the recording's load-cell observables (ingest's discharge
// analysis of the logged platform force, in the record) and the simulated hopper's (the rig's
// platform force through the same core analysis), as compare's HopperData.
#pragma once

#include "graintwin/compare/observables.h"
#include "graintwin/ingest/record.h"
#include "graintwin/sim/rigs/hopper_rig.h"
#include "graintwin/sim/rigs/hopper_run.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/twin/experiment_source.h"
#include "graintwin/twin/slump_capture.h"

namespace graintwin::twin {

using HopperInputs = sim::rigs::RigInputs<sim::rigs::HopperRigDef>;

// force_time (t = 0 at the gate opening), its noise sigma, arrival time, discharged mass,
// discharge time and mass flow rate with the uncertainties ingest recorded, the drop height.
compare::HopperData recordHopperData(const ingest::ExperimentRecord& record);

struct HopperRun {
  sim::rigs::HopperScene scene;
  sim::rigs::HopperOutcome outcome;
};

// Builds and runs the hopper rig, progress as for the slump ("fill", "discharge"). `control`
// (sim/run_driver.h) adds stop requests, checkpoints and resuming: the run's outcome lives in
// its rig state, so a resumed run gives the same outcome (outcome.interrupted after a stop).
HopperRun runHopperRig(const HopperInputs& inputs, const RunProgress& progress = {},
                       const sim::RunControl& control = {});

// The simulated platform force and its discharge observables (core's analysis in the rig).
compare::HopperData simulationHopperData(const HopperRun& run);

// The two sides with their provenance (the experiment's inputs and hashes; the rig, material,
// overrides and run facts of the simulation).
compare::Observables experimentHopperObservables(const ExperimentSource& experiment);
compare::Observables simulationHopperObservables(const HopperRun& run, const HopperInputs& inputs,
                                                 const std::string& rig_reason);

}  // namespace graintwin::twin
