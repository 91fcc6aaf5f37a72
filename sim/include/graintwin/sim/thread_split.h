// The particles' split between the threads: one contiguous range of particle indices per thread
// (the particles are ordered by cell, so a range is a slab of space), the range each thread
// starts on in every per-particle loop of a step. A particle's data then stays in the cache of
// the core that moves it and computes its forces; only the pairs across a range's two ends are
// shared between cores.
// (Interleaved chunks of 256 particles, the split before, made most pairs cross between cores.)
//
// The ranges hold equal work, and work is learnt, not counted: a contact's cost depends on its
// state (in settle10k a contact in the upper half of the bed costs 1.4 times one at the bottom,
// at equal pair slots), so the threads time their share of each step and the split moves until
// the times agree. The learnt cost of a particle travels with it through the list rebuilds.
// Which thread handles a particle never changes what is computed for it. The ranges are where
// each thread starts: a thread done with its own takes the chunks left in the other's
// (ChunkCursor in sim/src/work_partition.h), so a core the machine holds up for a moment is not
// waited for.
#pragma once

#include <cstdint>
#include <vector>

namespace graintwin::sim {

// Indices [first, last): a thread's particles or bodies.
struct IndexRange {
  std::int32_t first = 0, last = 0;
};

class ThreadSplit {
 public:
  // Starts afresh with `parts` ranges over particles of estimated relative costs (> 0).
  void reset(std::vector<double> cost, int parts);
  // Forgets everything (the next use must reset()).
  void clear();
  // After a list build: new particle k was particle old_of[k] (an index past the known particles
  // is one added since: it gets their mean cost). Re-splits by the carried costs.
  void reorder(const std::vector<std::int32_t>& old_of);
  // Whether the split covers n particles in `parts` ranges.
  bool fits(std::int32_t n, int parts) const;
  // parts + 1 bounds: part q is particles [bounds()[q], bounds()[q + 1]).
  const std::vector<std::int32_t>& bounds() const { return bounds_; }
  // Busy time spent on part q's particles [s]; any thread may add (the threads share the last
  // chunks of a part, work_partition.h).
  void addBusy(int part, double seconds);
  // Busy time of part q since the last rebalance [s].
  double busySeconds(int part) const { return busy_[part].seconds; }
  // One step's busy times are in (called once per step, serially).
  void stepTimed() { ++timed_steps_; }
  // When the parts' busy times over at least `min_steps` timed steps differ by more than
  // `tolerance` (relative to their mean), scales each part's costs by its measured time per unit
  // cost and re-splits. Returns whether the bounds moved.
  bool rebalance(double tolerance, std::int64_t min_steps);

 private:
  struct alignas(64) Busy {  // one cache line each: the threads write theirs every phase
    double seconds = 0;
  };
  void split();
  void clearBusy();
  std::vector<double> cost_;          // per particle, relative units (mean 1 after a rebalance)
  std::vector<std::int32_t> bounds_;  // parts + 1
  std::vector<Busy> busy_;            // per part, since the last rebalance
  std::int64_t timed_steps_ = 0;      // steps in busy_
};

}  // namespace graintwin::sim
