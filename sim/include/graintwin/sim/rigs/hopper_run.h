// The hopper protocol: pour the fill into the hopper with the gate shut and let it come to rest
// (or reach the fill time limit), measure the fill's bulk density, open the gate from that
// moment (t_gate; force_time's t = 0), run until the discharge has ended (no particle has left
// the hopper for flow_stop_time and the kinetic energy is below 1/2 M v_rest^2) or the time
// limit, then measure: the platform's normal force against time at the load cell's rate, the
// discharge observables of that signal, the drained angle in the hopper, the pile below, and
// the mass accounting by particles (filled = in the hopper + on the platform + lost + in flight).
// The protocol is two phases of the run driver (run_driver.h), "fill" and "discharge"; the state
// they keep (fill measurement, gate time, the count below the hopper and the last exit time,
// wall times) goes into checkpoints.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "graintwin/core/discharge_analysis.h"
#include "graintwin/core/drained_angle.h"
#include "graintwin/core/time_series.h"
#include "graintwin/sim/bulk_density.h"
#include "graintwin/sim/rigs/hopper_scene.h"
#include "graintwin/sim/rigs/pile_measure.h"
#include "graintwin/sim/run_driver.h"

namespace graintwin::sim {
class Simulation;
}

namespace graintwin::sim::rigs {

enum class HopperPhase { fill, discharge };

// Called every `every` steps and once at each phase's end with the running simulation.
struct HopperObserver {
  std::function<void(const Simulation&, HopperPhase)> progress;
  std::int64_t every = 200;
};

// Where the grains (free spheres and clumps, each counted once) are: in the hopper (centre
// above the base minus one particle reach), on the platform (centre above the platform's
// surface, below that), lost (fallen past the platform onto the catch floor), in flight (between
// hopper and platform, moving up or down faster than 0.2 m/s: falling or bouncing; counted
// there, not on the platform).
struct MassAccount {
  size_t filled = 0, in_hopper = 0, on_platform = 0, lost = 0, in_flight = 0;  // grains
  double filled_kg = 0, in_hopper_kg = 0, on_platform_kg = 0, lost_kg = 0, in_flight_kg = 0;
};
MassAccount accountMass(const Simulation& sim, const HopperScene& scene);

// Grains that have left the hopper (centre below the base minus one particle reach).
size_t grainsBelowHopper(const Simulation& sim, const HopperScene& scene);

struct HopperOutcome {
  BulkDensity fill;                    // the poured fill in the hopper before the gate opened
  double gate_time = 0;                // s, simulation time of the gate opening (force_time t = 0)
  GateTiming gate;                     // s after gate_time: first gap, fully open
  bool fill_at_rest = false;           // false: the gate opened at the fill time limit
  bool discharge_ended = false;        // flow stopped and at rest; false: the time limit
  double last_exit_time = 0;           // s after the gate: the last grain left the hopper
  double end_time = 0;                 // s, simulation time at the end
  std::int64_t steps = 0;              // time steps, both phases
  size_t particles = 0;                // spheres at the end
  double kinetic_energy = 0;           // J, at the end
  MassAccount mass;                    // at the end
  TimeSeries force_time;               // s from the gate opening, N: platform normal force (from
                                       //   -baseline_time; each sample the mean over its interval)
  signals::DischargeResult discharge;  // the observables of force_time (core's analysis)
  PileProfile hopper_surface;          // m, h(r) of the material left in the hopper, mirrored to -r
  DrainedAngle drained;                // the crater fit of hopper_surface
  PileMeasurement pile_below;          // the pile on the platform (SI)
  double fill_wall_time = 0;           // s, wall clock of the fill phase
  double discharge_wall_time = 0;      // s, wall clock from the gate opening to the end
  std::vector<std::string> warnings;
  SimulationDef definition;  // the run's definition with the gate's motion (for outputs)
  bool interrupted = false;  // stopped by control.stop_requested: only the state so far
  std::string phase;         // the phase it ended in ("fill", "discharge")
};

// Runs the protocol. Returns the final simulation through `final_state` when given. `control`
// adds checkpoints, stop requests, resuming and phase progress (run_driver.h). Throws
// SimulationError on a blow-up and InputError for a definition the engine refuses (or a
// checkpoint of another run).
HopperOutcome runHopper(const HopperScene& scene, const HopperRigDef& rig,
                        const HopperObserver& observer = {},
                        std::unique_ptr<Simulation>* final_state = nullptr,
                        const RunControl& control = {});

// The platform's normal force [N] against time from the gate opening [s], from `gate_time -
// baseline` on (the force the particles exert on the platform, along its upward normal).
TimeSeries platformForce(const Simulation& sim, const HopperScene& scene, double gate_time,
                         double baseline);

// The measurements of a finished discharge (signal, drained angle, pile below, mass).
void measureHopper(const Simulation& sim, const HopperScene& scene, const HopperRigDef& rig,
                   HopperOutcome& out);

}  // namespace graintwin::sim::rigs
