// Builds the slump tester's simulation from a rig description and a material (SI, z up, base
// surface at z = 0, tube axis on z; see slump_rig.h for the frame).
//
// Walls: the tube as two half-tube meshes (`tube_pos_x`, `tube_neg_x`, boundary material), the
// base (granular: frozen spheres of the particle material on a hexagonal lattice, tops flush
// at z = 0, over the base diameter, on a disk `base_support`; plate: a disk `base_plate` of the
// particle material, i.e. a rough wall with the particle-particle coefficients), the base pipe's
// outside `base_pipe`, and a catch floor `catch_floor` with its rim `catch_rim` for grains that
// spill over the base's edge. Fill: poured at the rig's rate from the top of the tube.
#pragma once

#include "graintwin/sim/rigs/material_set.h"
#include "graintwin/sim/rigs/slump_rig.h"
#include "graintwin/sim/simulation_def.h"

namespace graintwin::sim::rigs {

struct SlumpScene {
  SimulationDef def;        // the fill phase: the tube fixed, the pour running
  size_t fill_count = 0;    // particles (or clumps) poured
  double fill_mass = 0;     // kg, expected mass of the fill (count x mean particle mass)
  double pour_end = 0;      // s, when the last particles are inserted
  double cohesion_pp = 0;   // J/m^3, particle-particle C_e the run uses (scaled to its E)
  int tube_mesh_first = 0;  // index of the first half-tube mesh in def.meshes (two follow)
};

SlumpScene buildSlumpScene(const SlumpRigDef& rig, const MaterialSet& material);

// The fill definition with the tube released from `release_time` [s] on: swing-arm halves
// rotating apart, or the whole tube lifted. The end time and the rest criteria for the slump.
SimulationDef releasedDef(const SlumpScene& scene, const SlumpRigDef& rig, double release_time);

// Kinetic energy [J] below which the rig counts as at rest: 1/2 M v_rest^2.
double restEnergy(const SlumpScene& scene, const SlumpRigDef& rig);

}  // namespace graintwin::sim::rigs
