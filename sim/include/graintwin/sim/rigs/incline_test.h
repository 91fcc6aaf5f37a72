// The inclined plane's protocol and measurement (incline_rig.h): the particle is placed touching
// the plane at the start tilt, settles, then the plane turns at the tilt rate. Slip: the
// particle's centre of mass has moved `slip_distance` down the slope, in the plane's frame,
// from where it was when the tilting started; slip_angle = the tilt at that moment (the plane's
// actual normal). mu_s = tan(slip_angle) (observables.md).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "graintwin/core/time_series.h"
#include "graintwin/sim/rigs/incline_rig.h"
#include "graintwin/sim/run_driver.h"
#include "graintwin/sim/simulation_def.h"

namespace graintwin::sim::rigs {

struct InclineMeasurement {
  bool slipped = false;       // false: no slip up to max_angle
  double slip_angle = 0;      // rad, tilt at slip
  double friction = 0;        // -, tan(slip_angle)
  double input_friction = 0;  // -, mu_s of the plane's interaction (for comparison)
  double slip_time = 0;       // s
  std::int64_t steps = 0;     // -
  TimeSeries tilt;            // rad, the plane's tilt against time
  TimeSeries displacement;    // m, down the slope since the tilting started
  std::vector<std::string> warnings;
  bool interrupted = false;  // stopped by control.stop_requested: only the state so far
  std::string phase;         // the phase it ended in ("settle", "tilt")
};

// The incline's definition (the plane with its motion; the run places the particle).
SimulationDef inclineDef(const InclineRigDef& rig, const MaterialSet& m);

// Two phases of the run driver (run_driver.h): "settle" (the particle comes to rest on the
// plane) and "tilt" (to the slip or the end); `control` adds checkpoints, stop requests,
// resuming and phase progress.
InclineMeasurement runIncline(const InclineRigDef& rig, const MaterialSet& m,
                              std::unique_ptr<Simulation>* final_state = nullptr,
                              const RunControl& control = {});

}  // namespace graintwin::sim::rigs
