// The slump tester (shared/reference/rigs.md) as a definition read from TOML
// (datasets/rigs/slump-*.toml, keys in docs/rigs.md). Every dimension, speed and time is a
// field here; lengths are in mm in the file (units in the key names), SI in the struct.
//
// Geometry: the base surface is the plane z = 0, the tube axis the z axis, the tube split by
// the plane x = 0 into two halves. Release "swing_arm": each half rotates about a horizontal
// axis parallel to y through (+-pivot_offset, 0, pivot_height), outward, at swing_speed
// through swing_angle. Release "lift": the whole tube rises at lift_speed through lift_distance
// (the conventional lifted-cylinder slump).
#pragma once

#include <cstdint>
#include <string>

#include "graintwin/core/config.h"
#include "graintwin/core/pile_profile.h"

namespace graintwin::sim::rigs {

enum class ReleaseKind { swing_arm, lift };
enum class BaseKind { granular, plate };

struct SlumpRigDef {
  std::string name;    // the rig's name, for outputs
  std::string source;  // the file it was read from
  // Tube.
  double tube_inner_diameter = 0.06;  // m, I.D. (> 0)
  double tube_length = 0.2;           // m, height of the tube above the base (> fill_height)
  double tube_gap = 0;                // m, gap between the tube's bottom edge and the base (>= 0)
  int tube_facets = 64;               // -, flat facets around the whole tube, multiple of 4, >= 8
  // Fill (loose pouring into the tube).
  double fill_height = 0.15;         // m, target fill height (< tube_length)
  double packing_fraction = 0;       // -, of the poured fill, for the particle count; 0: from
                                     //    the material's loose bulk density / solid density
  double pour_rate = 20000;          // 1/s, particles per second (> 0)
  double pour_region_height = 0.03;  // m, height of the insertion region at the tube's top
  double pour_speed = 0.5;           // m/s, downward speed of the poured particles
  double fill_time_limit = 2.0;      // s, release at rest or at this time at the latest
  // Release.
  ReleaseKind release = ReleaseKind::swing_arm;
  double pivot_height = 0.35;  // m, pivot axes above the base surface (> tube_length)
  double pivot_offset = 0;     // m, each pivot's lateral distance from the axis (>= 0)
  double swing_speed = 10;     // rad/s, angular speed of each half (> 0)
  double swing_angle = 0.6;    // rad, swing of each half (0, pi/2]
  double lift_speed = 0.1;     // m/s, lifted variant: tube speed (> 0)
  double lift_distance = 0.2;  // m, lifted variant: how far it rises (> 0)
  // Base.
  BaseKind base = BaseKind::granular;
  double base_diameter = 0.15;  // m, I.D. of the base pipe or the plate (> tube I.D.)
  double catch_depth = 0.05;    // m, catch floor below the base surface for spilled grains
  double catch_diameter = 0.4;  // m, catch floor's surrounding wall (> base_diameter)
  // Run.
  double dt = 0;  // s, time step; 0: min(rayleigh_fraction T_R, t_c / collision_steps)
  double rayleigh_fraction = 0.25;     // -, dt as a fraction of the Rayleigh time, (0, 1]
  double collision_steps = 20;         // -, steps per Hertz collision at the expected speed, >= 10
  double expected_impact_speed = 1.0;  // m/s, for the Hertz collision-time check
  double rest_speed = 0.005;           // m/s, at rest when the kinetic energy < 1/2 M v^2
  double slump_min_time = 0.3;         // s after release, never at rest before this
  double slump_time_limit = 3.0;       // s after release, stop here at the latest
  std::uint64_t seed = 1;              // -, random seed (sizes, placement)
  int threads = 0;                     // -, OpenMP threads; 0: all
  double snapshot_interval = 0.05;     // s, particle snapshots in outputs; 0: key states only
  // Measurement (observables.md).
  double profile_grid = 1e-3;    // m, side-view grid spacing (> 0)
  FlankWindow window;            // flank fit window, fractions of the pile height
  double failed_fraction = 0.9;  // -, column_failed: pile height < this x fill height
  int radial_sectors = 16;       // -, sectors averaged for h(r) (>= 1)
};

// Reads a rig file's root table (`[rig] type = "slump"`); errors name the file, line and key.
SlumpRigDef readSlumpRig(const ConfigTable& root);

}  // namespace graintwin::sim::rigs
