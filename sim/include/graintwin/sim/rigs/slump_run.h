// The slump protocol: pour the fill into the closed tube and let it come to rest (or reach the
// fill time limit), measure the loose-poured bulk density in the tube, release the tube
// (swing-arm halves or lift) from that moment, run until the pile is at rest (kinetic energy
// below 1/2 M v_rest^2 after the minimum time) or the time limit, and measure the pile.
//
// The release time is only known once the fill has settled: the tube's motion is set then
// (Simulation::setMeshMotion), in the same simulation. The protocol is two phases of the run
// driver (run_driver.h), "fill" and "slump"; the state they keep (release time, the fill's
// measurement, wall times) goes into checkpoints, so a run resumed in either phase ends as an
// uninterrupted one.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "graintwin/sim/bulk_density.h"
#include "graintwin/sim/rigs/pile_measure.h"
#include "graintwin/sim/rigs/slump_scene.h"
#include "graintwin/sim/run_driver.h"

namespace graintwin::sim::rigs {

enum class SlumpPhase { fill, slump };

// Called every `every` steps and once at each phase's end with the running simulation.
struct SlumpObserver {
  std::function<void(const Simulation&, SlumpPhase)> progress;
  std::int64_t every = 200;
};

struct SlumpOutcome {
  BulkDensity fill;                   // the poured fill in the tube before release
  double release_time = 0;            // s
  bool fill_at_rest = false;          // false: released at the fill time limit
  bool slump_at_rest = false;         // false: stopped at the slump time limit
  double end_time = 0;                // s
  std::int64_t steps = 0;             // time steps, both phases
  size_t particles = 0;               // spheres at the end (frozen base included)
  double kinetic_energy = 0;          // J, at the end
  PileMeasurement pile;               // SI
  bool column_failed = false;         // pile height < failed_fraction x fill height
  double fill_wall_time = 0;          // s, wall clock of the fill phase
  double slump_wall_time = 0;         // s, wall clock of the release and slump
  std::vector<std::string> warnings;  // fill off its target height, phases not at rest
  SimulationDef definition;           // the run's definition with the release motion (for outputs)
  bool interrupted = false;           // stopped by control.stop_requested: only the state so far
  std::string phase;                  // the phase it ended in ("fill", "slump")
};

// Runs the protocol. Returns the final simulation through `final_state` when given. `control`
// adds checkpoints, stop requests, resuming and phase progress (run_driver.h). Throws
// SimulationError on a blow-up and InputError for a definition the engine refuses (or a
// checkpoint of another run).
SlumpOutcome runSlump(const SlumpScene& scene, const SlumpRigDef& rig,
                      const SlumpObserver& observer = {},
                      std::unique_ptr<Simulation>* final_state = nullptr,
                      const RunControl& control = {});

// The pile observables of a simulation at rest (SI), with column_failed against `fill_height`.
void measureSlump(const Simulation& sim, const SlumpRigDef& rig, double fill_height,
                  SlumpOutcome& out);

}  // namespace graintwin::sim::rigs
