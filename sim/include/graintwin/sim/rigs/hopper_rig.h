// The flat-bottomed hopper on a load platform (shared/reference/rigs.md) as a definition read
// from TOML (datasets/rigs/hopper-*.toml, keys in docs/rigs.md). Every dimension, speed and
// time is a field here; lengths are in mm in the file (units in the key names), SI here.
//
// Geometry: the platform's top surface is the plane z = 0, the hopper axis the z axis; the
// hopper's flat base (with the centred opening) lies at z = drop_height, its vertical walls
// rise from there. The gate is a plate just below the base (gate_clearance) that covers the
// opening: "slide" moves it along +x at slide_speed through slide_travel, "swing" turns it
// down about a hinge parallel to y at the opening's -x edge at swing_speed through
// swing_angle. The gate opens at t_gate = the end of the fill; force_time has t = 0 there.
#pragma once

#include <cstdint>
#include <string>

#include "graintwin/core/config.h"
#include "graintwin/core/pile_profile.h"

namespace graintwin::sim::rigs {

enum class HopperShape { cylindrical, rectangular };
enum class GateKind { slide, swing };

struct HopperRigDef {
  std::string name;    // the rig's name, for outputs
  std::string source;  // the file it was read from
  // Hopper: vertical walls on a flat base with a centred circular opening.
  HopperShape shape = HopperShape::cylindrical;
  double inner_diameter = 0.15;    // m, cylindrical: I.D. of the walls (> opening)
  double width = 0.15;             // m, rectangular: inner size along x (> opening)
  double depth = 0.15;             // m, rectangular: inner size along y (> opening)
  double wall_height = 0.2;        // m, height of the walls above the base (> fill_height)
  double opening_diameter = 0.04;  // m, the centred opening in the base (> 0)
  // Gate.
  GateKind gate = GateKind::slide;
  double gate_clearance = 5e-4;  // m, the gate plate's gap below the base (>= 0, < mean radius)
  double slide_speed = 1.0;      // m/s, slide gate: plate speed (> 0)
  double slide_travel = 0;       // m, slide gate: how far it moves; 0: clear of the hopper
  double swing_speed = 20;       // rad/s, swing gate: angular speed (> 0)
  double swing_angle = 1.5708;   // rad, swing gate: how far it turns down, (0, pi]
  // Platform (the load cell) and the catch floor below it.
  double drop_height = 0.2;        // m, hopper base (outlet) above the platform (> 0)
  double platform_diameter = 0.4;  // m, the platform disk (> opening)
  double sampling_rate = 1000;     // 1/s, load-cell sampling rate (mean over each interval)
  double catch_depth = 0.05;       // m, catch floor below the platform (> 0)
  double catch_diameter = 0.6;     // m, the catch floor's rim (> platform_diameter)
  // Fill (loose pouring into the closed hopper).
  double fill_height = 0.14;         // m, target fill height above the base (< wall_height)
  double packing_fraction = 0;       // -, for the particle count; 0: from the material's
                                     //    fill bulk density / solid density
  double pour_rate = 40000;          // 1/s, particles per second (> 0)
  double pour_region_height = 0.04;  // m, insertion region below the walls' top
  double pour_speed = 1.0;           // m/s, downward speed of the poured particles
  double fill_time_limit = 2.0;      // s, the gate opens at rest or at this time at the latest
  // Run.
  double dt = 0;  // s, time step; 0: min(rayleigh_fraction T_R, t_c / collision_steps)
  double rayleigh_fraction = 0.25;     // -, dt as a fraction of the Rayleigh time, (0, 1]
  double collision_steps = 16;         // -, steps per Hertz collision at the expected speed
  double expected_impact_speed = 2.0;  // m/s, for the Hertz collision-time check
  double neighbor_skin = 0;            // m, Verlet skin of the neighbour list; 0: the engine's
                                       //    (25 % of the largest diameter)
  double rest_speed = 0.005;           // m/s, at rest when the kinetic energy < 1/2 M v^2
  double flow_stop_time = 0.3;         // s, discharge ended: no particle left the hopper for
                                       //    this long (and at rest)
  double discharge_time_limit = 20;    // s after the gate opens, stop here at the latest
  std::uint64_t seed = 1;              // -, random seed (sizes, placement)
  int threads = 0;                     // -, OpenMP threads; 0: all
  double snapshot_interval = 0.1;      // s, particle snapshots in outputs; 0: key states only
  // Measurement (observables.md "Hopper discharge").
  double baseline_time = 0.05;  // s, signal before the gate opening kept for the baseline
  double flow_fit_low = 0.2;    // -, fraction of the discharged mass starting the rate fit
  double flow_fit_high = 0.8;   // -, fraction ending it
  double settle_window = 0.1;   // s, tail of the signal averaged for the final reading
  int median_window = 5;        // samples, odd: running median of the signal before the
                                //   arrival detection and the mass crossings (the
                                //   analysis' default; wider plays a load cell's low-pass)
  double profile_grid = 1e-3;   // m, profile grid spacing (> 0)
  FlankWindow window;           // flank fit window, fractions of the pile height
  int radial_sectors = 16;      // -, sectors averaged for h(r) (>= 1)

  // Half the hopper's smallest inner size, m (the radius for the cylindrical shape).
  double innerHalfWidth() const;
};

// Reads a rig file's root table (`[rig] type = "hopper"`); errors name the file, line and key.
HopperRigDef readHopperRig(const ConfigTable& root);

}  // namespace graintwin::sim::rigs
