// Pieces every rig description shares: the run table (time step, seed, threads), a particle's
// orientation, the material's two materials and interactions in a SimulationDef, and the time
// step of a rig from the Rayleigh and Hertz times.
#pragma once

#include <cstdint>

#include "graintwin/core/config.h"
#include "graintwin/sim/quaternion.h"
#include "graintwin/sim/rigs/material_set.h"
#include "graintwin/sim/simulation_def.h"

namespace graintwin::sim::rigs {

// `[run]` of the single-particle rigs and the drum (keys in docs/rigs.md).
struct RigRunDef {
  double dt = 0;                       // s, time step; 0: from the advice below
  double rayleigh_fraction = 0.25;     // -, dt as a fraction of the Rayleigh time, (0, 1]
  double collision_steps = 20;         // -, steps per Hertz collision at the expected speed
  double expected_impact_speed = 1.0;  // m/s, for the Hertz collision time
  std::uint64_t seed = 1;              // -, random seed (sizes, placement)
  int threads = 0;                     // -, OpenMP threads; 0: all
  double snapshot_interval = 0;        // s, particle snapshots in outputs; 0: first and last
};

// Reads `[run]`; `defaults` gives the values of absent keys. Without `impact_speed_key` the
// rig knows its impact speed itself and `expected_impact_speed_m_s` is not a key.
RigRunDef readRigRun(const ConfigTable& t, const RigRunDef& defaults, bool impact_speed_key = true);

// An orientation from a table: `axis` ([x, y, z], any length > 0) with `angle_deg` (rotation
// about the axis, right-handed), or `euler_zyx_deg` ([yaw, pitch, roll]: intrinsic rotations
// about z, then the new y, then the new x, i.e. R = Rz(yaw) Ry(pitch) Rx(roll)). Neither:
// the identity. Both: an error. The rotation maps the particle's own frame to the world's.
Quaternion readOrientation(const ConfigTable& t);

// The material's particle and boundary materials and their interactions (C_e scaled to the
// run's modulus, effectiveCohesion), the contact models and the clump shapes; returns the
// particle-particle C_e used [J/m^3].
double addRigMaterials(SimulationDef& def, const MaterialSet& m);

// dt for a rig: `run.dt` when > 0, else min(rayleigh_fraction T_R, t_c / collision_steps) with
// T_R of the smallest radius `r_min` [m] of the particle material and t_c the Hertz time of a
// body of mass `m_star` [kg] and radius `r_star` [m] against a wall of `wall` at the expected
// impact speed.
double rigTimeStep(const RigRunDef& run, const MaterialSet& m, const MaterialDef& wall,
                   double r_min, double m_star, double r_star);

}  // namespace graintwin::sim::rigs
