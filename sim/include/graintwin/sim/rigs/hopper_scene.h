// Builds the flat-bottomed hopper's simulation from a rig description and a material (SI, z up,
// platform surface at z = 0, hopper base at z = drop_height, axis on z; see hopper_rig.h).
//
// Walls (boundary material, perspex): the hopper's vertical wall `hopper_wall` (a cylinder), its
// flat base `hopper_base` (an annulus around the opening); rectangular: walls and base as one
// mesh `hopper` (hopper_box_mesh.h). Then the gate `gate` (a disk a clearance
// below the base, covering the opening with one largest particle diameter to spare), the load
// platform `platform` (a disk at z = 0), the catch floor `catch_floor` (a plane catch_depth
// below the platform) with its rim `catch_rim`. Fill: poured at the rig's rate from the top of
// the hopper while the gate is shut.
#pragma once

#include <vector>

#include "graintwin/sim/rigs/hopper_rig.h"
#include "graintwin/sim/rigs/material_set.h"
#include "graintwin/sim/simulation_def.h"

namespace graintwin::sim::rigs {

struct HopperScene {
  SimulationDef def;         // the fill phase: gate shut, the pour running
  size_t fill_count = 0;     // particles (or clumps) poured
  double fill_mass = 0;      // kg, expected mass of the fill (count x mean particle mass)
  double pour_end = 0;       // s, when the last particles are inserted
  double cohesion_pp = 0;    // J/m^3, particle-particle C_e the run uses (scaled to its E)
  double base_z = 0;         // m, the hopper base's height (the outlet), = drop_height
  double reach = 0;          // m, largest particle reach (radius; clumps: bounding radius)
  double gate_radius = 0;    // m, the gate disk's radius
  size_t gate_wall = 0;      // index of `gate` in def.walls
  size_t platform_wall = 0;  // index of `platform` in def.walls
};

HopperScene buildHopperScene(const HopperRigDef& rig, const MaterialSet& material);

// The gate's motion opening it from `gate_time` [s]: slide along +x, or swing down about the
// hinge at the gate's -x edge.
std::vector<MotionSegmentDef> gateMotion(const HopperScene& scene, const HopperRigDef& rig,
                                         double gate_time);

// Times from the start of the gate's motion [s]: until a gap first opens under the opening
// (slide: the gate's trailing edge reaches the opening's edge, (r_gate - r_open) / v; swing: at
// once), and until the opening is fully uncovered (slide: (r_gate + r_open) / v; swing: the turn
// to vertical, or the whole swing when smaller).
struct GateTiming {
  double first_gap = 0;   // s
  double fully_open = 0;  // s
};
GateTiming gateTiming(const HopperScene& scene, const HopperRigDef& rig);

}  // namespace graintwin::sim::rigs
