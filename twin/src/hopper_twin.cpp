#include "graintwin/twin/hopper_twin.h"

#include "graintwin/compare/observables_io.h"
#include "graintwin/sim/rigs/hopper_scene.h"
#include "graintwin/sim/simulation.h"
#include "graintwin/twin/side_observables.h"

namespace graintwin::twin {

namespace {

// A scalar of the record with its uncertainty attribute ("uncertainty" or "stderr").
std::optional<compare::Quantity> recordQuantity(const ingest::ExperimentRecord& r,
                                                const std::string& key) {
  const ingest::ScalarObservable* o = r.observable(key);
  if (!o) return std::nullopt;
  compare::Quantity q{o->value, std::nullopt};
  for (const char* a : {"uncertainty", "stderr"})
    if (auto it = o->attributes.find(a); it != o->attributes.end()) q.uncertainty = it->second;
  return q;
}

}  // namespace

compare::HopperData recordHopperData(const ingest::ExperimentRecord& r) {
  compare::HopperData d;
  if (const auto* f = r.seriesObservable("force_time")) d.force_time = f->series;
  if (auto it = r.events.find("noise_sigma_N"); it != r.events.end())
    d.force_noise_sigma = it->second;
  d.arrival_time = recordQuantity(r, "arrival_time_s");
  d.discharged_mass = recordQuantity(r, "discharged_mass_kg");
  d.discharge_time = recordQuantity(r, "discharge_time_s");
  d.mass_flow_rate = recordQuantity(r, "mass_flow_rate_kg_s");
  if (r.manifest.rig.drop_height > 0) d.drop_height = r.manifest.rig.drop_height;
  return d;
}

HopperRun runHopperRig(const HopperInputs& in, const RunProgress& progress,
                       const sim::RunControl& control) {
  HopperRun run;
  run.scene = sim::rigs::buildHopperScene(in.rig, in.material);
  sim::rigs::HopperObserver observer;
  double gate = -1;
  observer.progress = [&](const sim::Simulation& s, sim::rigs::HopperPhase phase) {
    if (!progress) return;
    if (phase == sim::rigs::HopperPhase::fill) {
      gate = s.time();
      return progress("fill", 0.0, s.time(), s.stepCount(), in.rig.fill_time_limit);
    }
    progress("discharge", gate, s.time(), s.stepCount(), gate + in.rig.discharge_time_limit);
  };
  run.outcome = sim::rigs::runHopper(run.scene, in.rig, observer, nullptr, control);
  return run;
}

compare::HopperData simulationHopperData(const HopperRun& run) {
  compare::HopperData d = compare::hopperDataFromDischarge(run.outcome.discharge);
  d.force_time = run.outcome.force_time;
  d.drop_height = run.scene.base_z;  // m, outlet above the platform
  return d;
}

}  // namespace graintwin::twin

namespace graintwin::twin {

compare::Observables experimentHopperObservables(const ExperimentSource& e) {
  compare::Observables obs;
  obs.label = "experiment";
  obs.provenance = experimentProvenance(e);
  obs.hopper = recordHopperData(e.record);
  return obs;
}

compare::Observables simulationHopperObservables(const HopperRun& run, const HopperInputs& in,
                                                 const std::string& rig_reason) {
  compare::Observables obs;
  obs.label = "simulation";
  obs.provenance.kind = "simulation (platform force)";
  addRunInputs(obs.provenance, in.sources.rig_path, in.sources.material_path, in.sources.overrides,
               in.material);
  const auto& o = run.outcome;
  obs.provenance.parameters.push_back({"rig chosen by", rig_reason});
  obs.provenance.parameters.push_back({"particles", std::to_string(o.particles)});
  obs.provenance.parameters.push_back({"gate_time_s", std::to_string(o.gate_time)});
  obs.provenance.parameters.push_back({"discharge_ended", o.discharge_ended ? "yes" : "no"});
  obs.hopper = simulationHopperData(run);
  return obs;
}

}  // namespace graintwin::twin
