// Pieces the filled rigs' scenes are built from (rig_setup.h has the materials): named walls,
// pours split over the material's shapes, the particles' reach, and the time step from a
// whole definition's advice.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "graintwin/sim/rigs/material_set.h"
#include "graintwin/sim/run_driver.h"
#include "graintwin/sim/simulation_def.h"

namespace graintwin::sim::rigs {

// A fixed wall (no motion); radius, length [m] and `inside` as WallDef has them.
WallDef rigWall(const std::string& name, const std::string& material, WallType type, Vec3 point,
                Vec3 normal, double radius = 0, double length = 0, bool inside = true);

// Largest distance a particle's surface reaches from its centre [m] (clumps: bounding radius).
double reachRadius(const MaterialSet& m);

// `base` (region, velocity, interval set) for `count` particles at `rate` [1/s]: one pour of
// spheres, or one per clump shape with the count and rate split by the shapes' fractions.
std::vector<PourDef> rigPours(const MaterialSet& m, PourDef base, size_t count, double rate);

// Sets def.dt [s]: `dt` when > 0, else min(rayleigh_fraction T_R, t_c / collision_steps) from
// the definition's advice (materials, sizes, expected impact speed).
void setRigTimeStep(SimulationDef& def, double dt, double rayleigh_fraction,
                    double collision_steps);

// The fill phase of a poured rig (run_driver.h): to the scene's end time (the fill time limit),
// or rest as the definition sets it, checked every 100 steps as Simulation::run does; then
// `finish(sim, at_rest)` measures the fill (at_rest: it stopped before the time limit).
RunPhase rigFillPhase(std::function<void(Simulation&, bool at_rest)> finish);

// The warning for a measured fill height [m] more than 5 % off the target [m]; "" otherwise.
std::string fillHeightWarning(double measured, double target);

}  // namespace graintwin::sim::rigs
