// The DEM engine: spheres, walls, Hertz-Mindlin with rolling resistance, velocity Verlet.
//
// Integration (kick-drift-kick velocity Verlet): v_half = v + dt/2 a(t); x += dt v_half; the
// contact law at t + dt sees every velocity at the same level, the predicted full-step value
// v_half + dt/2 a(t) (never half-step for some terms and full-step for others); then
// v = v_half + dt/2 a(t + dt). Angular velocities alike; the EDEM rolling torque acts in each
// half kick as a friction on the spin that can stop it but never reverse it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "graintwin/core/state_hash.h"
#include "graintwin/sim/clump_bodies.h"
#include "graintwin/sim/contact/contact_evaluator.h"
#include "graintwin/sim/mesh/sphere_mesh_contact.h"
#include "graintwin/sim/mesh_wall.h"
#include "graintwin/sim/neighbor_list.h"
#include "graintwin/sim/particles.h"
#include "graintwin/sim/simulation_def.h"
#include "graintwin/sim/thread_split.h"
#include "graintwin/sim/timestep.h"

namespace graintwin::sim {

struct PairContactBatch;  // sim/src/pair_kernels.h

// Force and torque that the particles exert on one wall or mesh, against time. wallForces()
// lists the walls in definition order, then the meshes.
struct WallForceHistory {
  std::string name;           // the wall's name
  std::vector<double> time;   // s
  std::vector<Vec3> force;    // N, on the wall
  std::vector<Vec3> torque;   // N m, on the wall about its reference point (its `point`)
};

// Particle state in id order, for outputs.
struct Snapshot {
  double time = 0;                 // s
  std::vector<std::int64_t> id;
  std::vector<Vec3> position;      // m
  std::vector<Vec3> velocity;      // m/s
  std::vector<Vec3> omega;         // rad/s
  std::vector<double> radius;      // m
  std::vector<std::int32_t> material;
};

class Simulation {
 public:
  // Below this many particles the loops of a step run on one thread, whatever the thread count:
  // forking costs more than it saves.
  static constexpr std::int32_t kMinParallelParticles = 512;
  // Validates the definition (InputError naming the field) and places the particles.
  explicit Simulation(SimulationDef def);

  // Advances one time step. Throws SimulationError on a blow-up, naming particle and step.
  void step();
  // Advances until `time` [s] (or rest, if configured); `progress` is called every
  // `progress_every` steps with the current simulation.
  void run(double until, const std::function<void(const Simulation&)>& progress = {},
           std::int64_t progress_every = 1000);
  bool atRest() const;

  double time() const { return time_; }                // s
  std::int64_t stepCount() const { return step_; }
  double dt() const { return def_.dt; }               // s
  const SimulationDef& def() const { return def_; }
  const TimeStepAdvice& timeStepAdvice() const { return advice_; }
  const ParticleArrays& particles() const { return particles_; }
  const ClumpBodies& bodies() const { return bodies_; }
  const std::vector<ClumpShapeProperties>& shapeProperties() const { return shape_properties_; }
  // After particles or clumps were added: rebuilds the lists (contact history of existing pairs
  // is kept). New particles keep the force they were given (their weight) until the next step.
  void particlesChanged();
  // Adds a clump of shape `shape` scaled by `factor` with its centre of mass at `x`; call
  // particlesChanged() once the additions are done (the next step() does it if not).
  void addClump(std::int32_t shape, double factor, std::int32_t material, const Vec3& x,
                const Quaternion& orientation, const Vec3& velocity, const Vec3& omega,
                std::int64_t& next_id);
  ParticleArrays& mutableParticles() { return particles_; }
  const NeighborList& neighbors() const { return neighbors_; }
  const std::vector<WallState>& walls() const { return walls_; }
  const std::vector<MeshWallState>& meshes() const { return meshes_; }
  const std::vector<WallForceHistory>& wallForces() const { return wall_history_; }
  const std::vector<PourState>& pourStates() const { return pour_states_; }
  // Particles deleted so far (particle_deletion.h): [0] those that left the domain, [1 + k]
  // those caught by sink k; deletedTotal() sums them.
  const std::vector<DeletionCount>& deletions() const { return deletions_; }
  DeletionCount deletedTotal() const;
  // Checkpoints (checkpoint.cpp): the whole evolving state, written atomically. `fingerprint`
  // identifies the configuration (e.g. its text); loading refuses a different one. Saving after
  // additions without particlesChanged() calls it first (which reorders particles and bodies:
  // indices held by the caller go stale, as after a step). `run_state`: the run driver's bytes
  // (run_driver.h), stored beside the state and handed back by loadCheckpoint.
  void saveCheckpoint(const std::string& path, const std::string& fingerprint,
                      const std::string& run_state = {});
  void loadCheckpoint(const std::string& path, const std::string& fingerprint,
                      std::string* run_state = nullptr);

  // Replaces the motion of wall `wall` (or mesh `mesh`) from now on: for protocols whose next
  // phase starts when a state is reached (a slump released once its fill is at rest).
  // Segments must start at or after time().
  void setWallMotion(size_t wall, std::vector<MotionSegmentDef> motion);
  void setMeshMotion(size_t mesh, std::vector<MotionSegmentDef> motion);

  int threads() const { return threads_; }
  void setThreads(int threads);

  double kineticEnergy() const;  // J, translational + rotational, summed in id order
  Snapshot snapshot() const;     // state in id order
  // Hash of positions, velocities and angular velocities in id order (determinism tests).
  StateHash stateHash() const;
  // Live contacts (overlapping pairs). std::logic_error if particles were added since the lists
  // were last built (by particlesChanged(), step() or saveCheckpoint()).
  size_t contactCount() const;

 private:
  void placeParticles();
  void resolveCoefficients();
  void computeForces();
  template <class Evaluator> void computeForcesWith();
  // The passes of computeForcesWith over a chunk of particles: each particle's own contacts (with
  // the reactions left in the pair slots), then the reactions gathered onto the second particles.
  template <class Evaluator>
  void pairPass(const IndexRange& particles);
  // pairPass for the models of sim/src/pair_kernels.h: the contacts found first, then evaluated
  // in lanes, then summed per particle (the same bits).
  template <class Evaluator>
  void pairPassInLanes(const IndexRange& particles);
  // Its first step: the chunk's contacts into `batch`, the slots apart cleared.
  template <class Evaluator>
  void triagePairs(const IndexRange& particles, PairContactBatch& batch);
  // The slots of particle i apart: no force, history cleared (capillary bridges aside).
  template <class Evaluator>
  void clearSlotApart(std::int32_t s);
  // Particle i's contacts with walls and meshes, added to its force, torque and spin resistance.
  template <class Evaluator>
  void surfaceContacts(std::int32_t i, Vec3& force, Vec3& torque, double& spin);
  template <bool kResist>
  void gatherPass(const IndexRange& particles);
  // The walls' force and torque totals of a force pass: sized before it, summed per block on its
  // threads, the blocks added in order by recordWalls().
  void prepareWallSums();
  void sumWallBlocks(const IndexRange& blocks);
  template <class Evaluator>
  void meshRowContacts(std::int32_t row, std::int32_t i, Vec3& force, Vec3& torque, double& spin);
  // Rebuilds the lists; particles i with (*removed)[i] set are deleted on the way.
  void rebuildLists(const std::vector<std::uint8_t>* removed = nullptr);
  // Walls and meshes whose removal step is reached are taken out; whether any was.
  bool removeDueSurfaces();
  // Deletes the particles (and clumps) that left the domain (leaving_domain = remove) or entered
  // a sink, counting them, and rebuilds the lists without them; whether any was deleted
  // (particle_deletion.cpp).
  bool deleteLeaving();
  // Marks the particles deleteLeaving() takes in doomed_ (clumps whole) and counts them.
  void markLeaving();
  // The box whose leaving is a blow-up: the domain, or all space when leaving deletes.
  void blowUpBox(Vec3& lo, Vec3& hi) const;
  // Whether particles were added since the lists were built (addClump without particlesChanged).
  bool listsStale() const;
  // Bounds of the threads' particle ranges (thread_split.h), split afresh when the particle or
  // thread count changed.
  const std::vector<std::int32_t>& threadRanges();
  std::vector<double> estimatedParticleCosts() const;
  void drift();
  void kickParticle(std::int32_t i, const Vec3& force, const Vec3& torque, double spin);
  void rebuildIfNeeded();
  void recordWalls();
  [[noreturn]] void checkBlowUp(std::int32_t bad_index, int reason, std::int64_t step) const;
  // m/s, particle i's half-step velocity (a clump member's: its body's, at the centre of mass).
  Vec3 halfStepVelocity(std::int32_t i) const;
  void checkEnergy();
  // Clump bodies (clump_dynamics.cpp).
  // The threads' body ranges, by the particle ranges their first members are in.
  const std::vector<std::int32_t>& bodyRanges();
  // First half kick and drift of bodies [first, last) and their members; updates the largest
  // squared member displacement [m^2] and the lowest index of a member gone astray.
  void driftBodyRange(const IndexRange& bodies, double& max_disp2, std::int32_t& bad);
  // Member forces summed per body for bodies [first, last), then (in a step) their final half
  // kick.
  void gatherBodyRange(const IndexRange& bodies);
  void sortBodiesByMembers();
  // New body k holds old body old_of_new[k]; a shorter list drops the bodies left out.
  void permuteBodies(const std::vector<std::int32_t>& old_of_new);
  void rebuildMemberLists();
  void copyMemberRows();  // ClumpBodies::member_arm and member_reference from the particles
  static Quaternion randomOrientation(Random& random);
  template <class IO>
  void transferState(IO& io, std::uint32_t version);
  // Pouring (pouring.cpp).
  void pourIfDue();
  // Places up to `count` particles of pour `pour`; adds their volume [m^3] to *placed_volume.
  size_t insertPour(size_t pour, size_t count, double* placed_volume = nullptr);
  // InputError: pour k (method pack) found room for only `placed` of `want` (its region is full
  // at `volume` [m^3] of them).
  [[noreturn]] void refuseFullPack(size_t k, size_t placed, size_t want, double volume) const;
  // Pours with a solid fraction: their count, from sizes drawn until their volume fills it.
  void drawPackCounts();

  SimulationDef def_;
  TimeStepAdvice advice_;
  ParticleArrays particles_;
  ClumpBodies bodies_;
  std::vector<ClumpShapeProperties> shape_properties_;  // per shape, at the shape's scale
  std::vector<PourState> pour_states_;  // per pour
  std::vector<Random> pour_random_;     // per pour, seeded from the simulation's seed
  std::vector<std::vector<double>> pour_pending_;  // m, per pour: radii that found no room yet
  std::vector<DeletionCount> deletions_;           // [0] the domain, [1 + k] sink k
  std::vector<std::uint8_t> doomed_;               // scratch of deleteLeaving(): per particle
  std::int64_t next_particle_id_ = 0;
  std::vector<WallState> walls_;
  std::vector<MeshWallState> meshes_;
  NeighborList neighbors_;
  std::vector<InteractionCoefficients> pair_coefficients_;  // [material_i * n + material_j]
  std::vector<InteractionCoefficients> wall_coefficients_;  // [wall * n + material]
  std::vector<InteractionCoefficients> mesh_coefficients_;  // [mesh * n + material]
  std::vector<WallForceHistory> wall_history_;
  std::vector<Vec3> wall_force_accum_, wall_torque_accum_;  // over the recording interval
  std::vector<Vec3> wall_force_step_, wall_torque_step_;    // scratch: this step's totals
  // This force pass's sums per block of wall contacts and wall [N, N m] (sumWallBlocks).
  std::vector<Vec3> wall_block_force_, wall_block_torque_;
  std::int32_t wall_sum_blocks_ = 0;
  std::vector<std::int32_t> wall_sum_bounds_;  // {0, wall_sum_blocks_}: one part for the threads
  int wall_accum_steps_ = 0;
  double next_wall_record_ = 0;
  double skin_ = 0;
  double wall_reach_ = 0;              // m, for rotating-wall displacement bounds
  double max_displacement_ = 0;        // m, of any particle since the last build
  double wall_displacement_ = 0;       // m, of any wall surface since the last build
  double last_kinetic_energy_ = -1;   // J, at the previous energy check (-1: none yet)
  double time_ = 0;
  std::int64_t step_ = 0;
  int threads_ = 1;
  ThreadSplit split_;                      // the particles' ranges per thread
  std::vector<std::int32_t> body_bounds_;  // the bodies' ranges per thread (bodyRanges())
  HistoryLayout layout_;           // per-contact state the contact model keeps
  bool kick_in_gather_ = false;    // computeForces() also applies the final half kick
  double interaction_range_ = 0;   // m, largest gap across which a force acts (capillary)
};

// Checks a definition without running it; throws InputError naming the bad field.
void validate(const SimulationDef& def);
// Time-step advice for a definition (Rayleigh and Hertz times over its materials and sizes).
TimeStepAdvice adviseTimeStep(const SimulationDef& def);

}  // namespace graintwin::sim
