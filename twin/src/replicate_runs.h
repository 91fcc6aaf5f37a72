// Private: running the simulation replicates of a twin (docs/twin.md, "Replicates"): replicate
// k runs with the seed seed + k (replicate 0 keeps the rig's seed, so a one-replicate twin is
// today's run), on `jobs` threads at once, each simulation on its share of the OpenMP threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "graintwin/twin/slump_capture.h"

namespace graintwin::twin::detail {

// seed, seed + 1, ..., seed + n - 1.
std::vector<std::uint64_t> replicateSeeds(std::uint64_t seed, size_t n);

// Replicates run at once: `jobs` when given (>= 1), else one per core up to n and up to the
// user's thread budget `user_threads` (--threads: > 0 threads in all, 0 all cores, < 0 not
// given). Replicates side by side scale better than one simulation's threads on a small rig
// (docs/twin.md gives the figures).
size_t replicateJobs(size_t n, int jobs, int user_threads);

// OpenMP threads of each of `jobs` simulations run at once: the user's budget shared between
// them when given (`user_threads` >= 0, 0 = all cores), else the rig's (`rig_threads`, 0 = all
// cores) but at most the cores' share; at least 1.
int threadsPerReplicate(int rig_threads, int user_threads, size_t jobs);

// Runs run(k) for k = 0 .. n-1, `jobs` at a time (1: in order on this thread). Every run ends
// before this returns; then the first exception (by k) is rethrown.
void forEachReplicate(size_t n, size_t jobs, const std::function<void(size_t)>& run);

// The progress of replicate k of n, `jobs` at a time: the first of each batch reports (one
// line per phase, the replicates named: "replicates 1-2 of 4: fill"), the others are silent.
RunProgress replicateProgress(const RunProgress& progress, size_t k, size_t n, size_t jobs);

// "1, 2, 3": the seeds as text for the provenance.
std::string seedsText(const std::vector<std::uint64_t>& seeds);

}  // namespace graintwin::twin::detail
