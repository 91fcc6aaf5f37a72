#include "replicate_runs.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

namespace graintwin::twin::detail {

std::vector<std::uint64_t> replicateSeeds(std::uint64_t seed, size_t n) {
  std::vector<std::uint64_t> seeds;
  for (size_t k = 0; k < n; ++k) seeds.push_back(seed + k);
  return seeds;
}

namespace {

int cores() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

size_t replicateJobs(size_t n, int jobs, int user_threads) {
  if (jobs >= 1) return std::max<size_t>(1, std::min<size_t>(n, static_cast<size_t>(jobs)));
  const int budget = user_threads > 0 ? std::min(user_threads, cores()) : cores();
  return std::max<size_t>(1, std::min(n, static_cast<size_t>(budget)));
}

int threadsPerReplicate(int rig_threads, int user_threads, size_t jobs) {
  const int share = std::max(1, cores() / static_cast<int>(std::max<size_t>(1, jobs)));
  if (user_threads >= 0) {
    const int budget = user_threads > 0 ? user_threads : cores();
    return std::max(1, budget / static_cast<int>(std::max<size_t>(1, jobs)));
  }
  return rig_threads > 0 ? std::min(rig_threads, share) : share;
}

void forEachReplicate(size_t n, size_t jobs, const std::function<void(size_t)>& run) {
  std::vector<std::exception_ptr> errors(n);
  auto guarded = [&](size_t k) {
    try {
      run(k);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  if (jobs <= 1) {
    for (size_t k = 0; k < n; ++k) guarded(k);
  } else {
    std::atomic<size_t> next{0};
    std::vector<std::thread> workers;
    for (size_t j = 0; j < std::min(jobs, n); ++j)
      workers.emplace_back([&] {
        for (size_t k = next++; k < n; k = next++) guarded(k);
      });
    for (auto& w : workers) w.join();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

RunProgress replicateProgress(const RunProgress& progress, size_t k, size_t n, size_t jobs) {
  if (!progress || k % std::max<size_t>(1, jobs) != 0) return {};
  if (n <= 1) return progress;
  const size_t last = std::min(n, k + std::max<size_t>(1, jobs));
  const std::string who = last == k + 1
                              ? "replicate " + std::to_string(k + 1)
                              : "replicates " + std::to_string(k + 1) + "-" + std::to_string(last);
  const std::string prefix = who + " of " + std::to_string(n) + ": ";
  return [progress, prefix](const std::string& phase, double start, double t, long long steps,
                            double aim) { progress(prefix + phase, start, t, steps, aim); };
}

std::string seedsText(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  for (std::uint64_t s : seeds) out += (out.empty() ? "" : ", ") + std::to_string(s);
  return out;
}

}  // namespace graintwin::twin::detail
