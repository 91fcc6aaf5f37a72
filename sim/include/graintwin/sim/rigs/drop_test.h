// The drop test's protocol and measurement (drop_rig.h). The particle falls from rest at
// `height` (simulated from `start_gap` above the plate at the free-fall speed), hits the plate
// and rebounds. Speeds are those of the centre of mass:
// - impact speed: |v| at the last step before the first contact (any sphere of the particle
//   overlapping the plate);
// - the first impact lasts from that contact to the last contact before the particle is clear:
//   a clump may hit with one member, rotate and hit with another (several contact spells);
//   the impact has ended once no sphere touches the plate and either the centre of mass rises
//   higher above the plate than the particle's bounding radius (no member can reach it before
//   the next fall) or it reaches the apex of its flight;
// - rebound speed: |v| at the first step after that last contact.
// restitution = rebound / impact speed (observables.md), or with drop.measure = "vertical" the
// ratio of the vertical components (a rebound height's measure: a tilted clump's rotation
// turns part of the rebound sideways).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "graintwin/core/time_series.h"
#include "graintwin/sim/rigs/drop_rig.h"
#include "graintwin/sim/run_driver.h"
#include "graintwin/sim/simulation_def.h"

namespace graintwin::sim::rigs {

struct DropMeasurement {
  double impact_speed = 0;          // m/s, |v| just before the first contact
  double rebound_speed = 0;         // m/s, |v| just after the last contact of the first impact
  double restitution = 0;           // -, speed_restitution or vertical_restitution (rig's measure)
  double speed_restitution = 0;     // -, rebound_speed / impact_speed (observables.md)
  double vertical_restitution = 0;  // -, -v_z after / v_z before
  double rebound_spin = 0;          // rad/s, |omega| after the impact
  double impact_time = 0;           // s, time of the first contact
  double contact_duration = 0;      // s, first contact to the last separation
  int contact_spells = 0;           // -, separate spells of contact within the impact
  bool complete = false;            // false: the impact had not ended at rebound_time_limit
  std::int64_t steps = 0;           // -, time steps taken
  TimeSeries height;                // m, centre of mass above the plate
  TimeSeries speed;                 // m/s, |v| of the centre of mass
};

// The input restitution of the plate's interaction in `m` (particle_particle or
// particle_boundary, as `rig.plate` says).
double plateRestitution(const DropRigDef& rig, const MaterialSet& m);

// The drop's definition with the plate's interaction at `restitution` (no particle yet: the
// run places it), and its time step.
SimulationDef dropDef(const DropRigDef& rig, const MaterialSet& m, double restitution);

// One drop in orientation `q` with the plate interaction's CoR at `restitution`.
DropMeasurement runDrop(const DropRigDef& rig, const MaterialSet& m, const Quaternion& q,
                        double restitution, std::unique_ptr<Simulation>* final_state = nullptr);

// One drop per orientation of the rig; the rig's restitution is their mean.
struct DropSeries {
  double input_restitution = 0;  // -, of the plate's interaction
  std::vector<DropMeasurement> drops;
  double restitution = 0;             // -, mean over the drops
  double restitution_std = 0;         // -, sample standard deviation over the drops (0 for one)
  std::vector<std::string> warnings;  // impacts that had not ended
  bool interrupted = false;  // stopped by control.stop_requested: the drops so far, no means
  std::string phase;         // where it stopped ("impact of drop 2 of 3")
};

// The drops, one after the other, each a run of the run driver (run_driver.h) with the phases
// "fall" (to the first contact) and "impact" (to its end); the checkpoint's rig state holds the
// drop under way and the drops done, so a run resumed in any drop ends as an uninterrupted one.
DropSeries runDrops(const DropRigDef& rig, const MaterialSet& m, double restitution,
                    std::unique_ptr<Simulation>* last_state = nullptr,
                    const RunControl& control = {});

}  // namespace graintwin::sim::rigs
