// Pouring: particles or clumps rained into the domain from an insertion region, at a set rate
// or all at once, placed without overlapping anything already there. Reproducible from the
// simulation's seed.
#pragma once

#include <string>

#include "graintwin/core/vec3.h"
#include "graintwin/sim/size_distribution.h"

namespace graintwin::sim {

class TriangleMesh;

enum class PourRegion { box, cylinder, mesh };  // mesh: inside a closed [[mesh]]

// How a pour finds room for its particles.
enum class PourMethod {
  attempts,  // each particle tries `attempts` random places per event (raining, at a rate)
  // All at once, wholly inside the region, at random without overlaps, sampling only where
  // room is left (pack_insertion.cpp), until all are placed or none more fits: no attempt count.
  pack,
};

struct PourDef {
  std::string material;       // name of a MaterialDef
  std::string shape;          // name of a ClumpShapeDef; empty: spheres
  size_t count = 0;           // particles (or clumps) to pour in total, > 0
  SizeDistributionDef size;   // radius (clumps: volume-equivalent radius) distribution
  PourRegion region = PourRegion::box;
  Vec3 region_min, region_max;  // m, box: where the centres may be placed
  Vec3 center;                // m, cylinder: centre of its bottom face (vertical axis)
  double radius = 0;          // m, cylinder radius
  double height = 0;          // m, cylinder height
  std::string mesh;           // name of a closed MeshWallDef, region "mesh": its inside
  double rate = 0;            // 1/s, particles per second; 0: all at once at start
  double start = 0;           // s, first insertion
  double interval = 0.005;    // s, between insertion events (rate > 0)
  Vec3 velocity;              // m/s, initial velocity (downward for raining)
  double velocity_jitter = 0; // m/s, uniform random extra per component
  int attempts = 60;          // placement tries per particle and event (method attempts)
  PourMethod method = PourMethod::attempts;
  // -, method pack: fill the region to this solid fraction (particle volume / region volume);
  // the count is then drawn at the start (sizes until their volume reaches it). 0: use count.
  double solid_fraction = 0;
};

// m^3, the volume of a pour's region (the mesh's, for a mesh region: pass its triangle mesh).
double pourRegionVolume(const PourDef& pour, const TriangleMesh* mesh);

// Progress of one pour, part of the simulation state (saved in checkpoints).
struct PourState {
  size_t inserted = 0;     // particles (or clumps) placed so far
  double next_time = 0;    // s, next insertion event
  double carry = 0;        // -, fractional particles owed by the rate
  bool done = false;
};

// Why a pour placed fewer than it was asked to.
enum class PourShortfall {
  none,        // placed everything (count)
  no_room,     // its last insertion event found no room in the region for all it owed
  unfinished,  // placed all it owed so far: the run ended before the pour (at its rate) did
};
const char* pourShortfallName(PourShortfall shortfall);  // "none", "no_room", "unfinished"

// What a pour was asked for and what it placed, derived from its definition and state (so a
// resumed run reports the same as an uninterrupted one).
struct PourOutcome {
  size_t requested = 0;  // PourDef::count
  size_t placed = 0;     // PourState::inserted
  PourShortfall shortfall = PourShortfall::none;
  bool complete() const { return shortfall == PourShortfall::none; }
};
PourOutcome pourOutcome(const PourDef& pour, const PourState& state);

}  // namespace graintwin::sim
