// The facts of one run (what summary.json and result.h5's /run hold), with units.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "graintwin/core/vec3.h"
#include "graintwin/sim/particle_deletion.h"
#include "graintwin/sim/pour.h"
#include "graintwin/sim/timestep.h"

namespace graintwin::sim {

class Simulation;

inline constexpr const char* kSummarySchema = "graintwin.simulation-summary";
inline constexpr int kSummarySchemaVersion = 1;

// Why the run ended.
enum class RunStop {
  end_time,     // reached the configured end time
  rest,         // kinetic energy fell below rest_kinetic_energy_j
  interrupted,  // SIGINT/SIGTERM: outputs hold the state up to the stop
  error,        // a SimulationError (blow-up): see RunSummary::message
};
const char* runStopName(RunStop stop);

// The last recorded force and torque on one wall.
struct WallFinal {
  std::string name;  // the wall's name
  Vec3 force;        // N, on the wall (mean over the last recording interval, or sample)
  Vec3 torque;       // N m, on the wall about its reference point
  bool removed = false;  // taken out of the scene (remove_at_s reached)
};

// Particles deleted for one cause: "domain" (left it) or a sink's name.
struct DeletedFinal {
  std::string cause;
  DeletionCount count;
};

// How one [[pour]] ended: asked for and placed.
struct PourFinal {
  size_t index = 0;      // the pour's position in the config (pour[index])
  std::string material;  // its material
  PourOutcome outcome;   // requested, placed and why short
  int attempts = 0;      // its placement tries per particle and event
};

struct RunSummary {
  std::string config_file;       // path as given on the command line ("" in tests)
  size_t particles = 0;          // number of spheres
  std::int64_t steps = 0;        // time steps taken
  double simulated_time = 0;     // s, time reached
  double end_time = 0;           // s, configured end time
  double dt = 0;                 // s, time step
  double wall_time = 0;          // s, wall-clock time of the stepping
  int threads = 1;               // OpenMP threads used
  double kinetic_energy = 0;     // J, translational + rotational, at the end
  size_t contacts = 0;           // overlapping particle pairs at the end
  int neighbor_list_builds = 0;  // neighbour-list builds, the first one included
  size_t snapshots = 0;          // particle snapshots written
  TimeStepAdvice advice;         // Rayleigh and Hertz times, suggested dt, warnings
  RunStop stop = RunStop::end_time;
  std::string message;           // where the run stopped and why (interruption, error)
  std::vector<WallFinal> walls;  // final force on every wall
  std::vector<PourFinal> pours;  // every pour, in config order
  std::vector<DeletedFinal> deleted;  // the domain, then every sink in config order
  std::string state_hash;        // Simulation::stateHash().hex() at the end
  std::int64_t resumed_from_step = -1;  // the checkpoint's step of a resumed run; -1: not resumed
};

// The facts of `sim` as it stands now.
RunSummary summarize(const Simulation& sim, double wall_time_s, RunStop stop, size_t snapshots);

// One line per pour that placed fewer than it was asked to, naming it and why
// ("pour[0]: placed 127 of 300 particles: no room in the insertion region after 60 attempts
// per particle ..."), for warnings on stderr.
std::vector<std::string> pourShortfalls(const RunSummary& summary);

// summary.json: units in the key names (simulated_time_s, kinetic_energy_j, force_N).
nlohmann::json toJson(const RunSummary& summary);
// Writes toJson(summary) to `path` atomically (indented, trailing newline).
void writeSummary(const std::string& path, const RunSummary& summary);

}  // namespace graintwin::sim
