// The bed scenes: spheres (or clumps) started at random in a 0.1 m x 0.1 m box and settled into
// a dense bed, and the dense bed loaded from a file.
#pragma once

#include <vector>

#include "bed_csv.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::bench {

// r = 2.5 mm, rho 1430 kg/m^3, E 1e7 Pa, nu 0.35, CoR 0.55, mu_s 0.6, mu_r 0.1 (EDEM), dt 1e-5 s;
// the spheres start on a loose lattice (pitch 1.2 d), each jittered within its cell and moving
// at up to 0.5 m/s per component in a random direction, and settle into a random dense bed.
sim::SimulationDef settleBedDef(size_t particles, double box_side = 0.1);
// The bed `bed` (bench/data/dense-bed-10k.csv) at rest in settleBedDef's box and material.
sim::SimulationDef denseBedDef(const std::vector<BedSphere>& bed, double box_side = 0.1);
// The same bed of two-sphere clumps (members of radius 2.5 mm, centres 2.5 mm apart).
sim::SimulationDef clumpBedDef(size_t clumps, double box_side = 0.1);
// settleBedDef's bed with each sphere a clump of one member: what the rigid-body integration
// costs per member, with the bed (contacts, pairs, size) held equal.
sim::SimulationDef singleSphereClumpBedDef(size_t clumps, double box_side = 0.1);
// `particles` spheres of radius 1.4 mm in an 84 mm x 40 mm drum turning at 30 rpm about the
// horizontal y axis, the drum a 2,048-triangle mesh or analytic walls (cylinder and two disks).
sim::SimulationDef drumDef(size_t particles, bool mesh);
// Runs the scene until the bed is at rest (mean speed below 1 mm/s) or 1.5 s.
void settle(sim::Simulation& simulation, bool verbose);

}  // namespace graintwin::bench
