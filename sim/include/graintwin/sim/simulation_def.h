// Everything a simulation is made from, as plain definition structs with units and defaults.
// Config parsing (scene_config.h) fills these in one place; tests build them directly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "graintwin/sim/clump.h"
#include "graintwin/sim/contact/contact_registry.h"
#include "graintwin/sim/material.h"
#include "graintwin/sim/mesh_wall.h"
#include "graintwin/sim/particle_deletion.h"
#include "graintwin/sim/pour.h"
#include "graintwin/sim/size_distribution.h"
#include "graintwin/sim/wall.h"

namespace graintwin::sim {

// One explicitly placed sphere.
struct SphereDef {
  std::string material;      // name of a MaterialDef
  Vec3 position;             // m
  double radius = 0;         // m, > 0
  Vec3 velocity;             // m/s
  Vec3 angular_velocity;     // rad/s
  bool frozen = false;       // never moves (granular bases, fixtures)
};

// Spheres placed on a jittered lattice inside a box, non-overlapping, all at once.
struct LatticeFillDef {
  std::string material;      // name of a MaterialDef
  std::string shape;         // name of a ClumpShapeDef; empty: spheres
  size_t count = 0;          // number of spheres or clumps (> 0)
  SizeDistributionDef size;  // radius distribution; for clumps, of the volume-equivalent radius
  Vec3 region_min, region_max;  // m, the box the centres are placed in
  double spacing_factor = 1.05;  // -, lattice pitch / largest diameter, >= 1
  Vec3 velocity;             // m/s, initial velocity of every sphere
  double velocity_jitter = 0;  // m/s, uniform random extra velocity per component
};

enum class WallForceSampling { mean, sample };  // mean over the interval, or the last step

struct SimulationDef {
  double dt = 1e-5;                 // s, time step (> 0)
  double end_time = 1.0;            // s, simulated time to run (> 0)
  Vec3 gravity{0, 0, -9.81};        // m/s^2
  Vec3 domain_min{-1, -1, -1};      // m, the domain: what a particle leaving it does is
  Vec3 domain_max{1, 1, 1};         // m, set by leaving_domain
  LeavingDomain leaving_domain = LeavingDomain::stop;  // stop the run, or delete the particle
  double skin = 0;                  // m, Verlet skin; 0: 25 % of the largest diameter
  int threads = 0;                  // OpenMP threads; 0: all available
  std::uint64_t seed = 1;           // random seed (sizes, placement, jitter)
  RollingModelKind rolling_model = RollingModelKind::edem;  // one for all interactions
  CohesionModelKind cohesion_model = CohesionModelKind::none;  // one for all interactions
  double snapshot_interval = 0;     // s, particle snapshots; 0: first and last only
  double wall_record_interval = 1e-3;  // s, wall force sampling (1 kHz, a load cell's rate)
  WallForceSampling wall_force_sampling = WallForceSampling::mean;
  double max_speed = 50;            // m/s, a faster particle is a blow-up
  double expected_impact_speed = 0; // m/s, for the Hertz-time check; 0: from gravity and domain
  bool allow_unsafe_dt = false;     // accept dt above the Rayleigh time (warning only)
  double rest_kinetic_energy = 0;   // J, stop early when the kinetic energy falls below; 0: off
  double rest_min_time = 0;         // s, do not stop for rest before this time

  std::vector<MaterialDef> materials;
  std::vector<ClumpShapeDef> shapes;
  std::vector<InteractionDef> interactions;
  std::vector<SphereDef> spheres;
  std::vector<LatticeFillDef> fills;
  std::vector<PourDef> pours;
  std::vector<WallDef> walls;
  std::vector<MeshWallDef> meshes;
  std::vector<SinkDef> sinks;  // regions whose particles are deleted
};

}  // namespace graintwin::sim
