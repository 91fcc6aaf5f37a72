// graintwin bench: speed and memory figures of the engine, one line per case and thread count:
// case=<name> particles=<N> threads=<T> steps=<S> seconds=<wall> particle_steps_per_s_per_core=<X>
// peak_rss_mb=<M> contacts=<C> coordination=<Z> (one line; C and Z are "-" for the rig cases)
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace graintwin::bench {

struct BenchResult {
  std::string name;
  size_t particles = 0;
  int threads = 1;
  std::int64_t steps = 0;
  double seconds = 0;       // s, wall time of the timed steps
  double cpu_seconds = 0;   // s, CPU time of the process (all threads) in the timed steps
  double peak_rss_mb = 0;   // MiB, process peak resident memory so far
  long long contacts = -1;  // -, particle-particle contacts after the timed steps; -1: not known
  // -, mean contacts per particle, 2 contacts / particles
  double coordination() const { return particles > 0 ? 2.0 * contacts / particles : 0.0; }
  double per_core() const { return particles * static_cast<double>(steps) / seconds / threads; }
};

std::string formatBenchLine(const BenchResult& r);
double peakRssMb();

struct BenchOptions {
  std::vector<std::string> cases{"settle10k"};  // which cases to run
  std::vector<int> threads{1, 2};               // thread counts to time
  std::int64_t steps = 20000;                   // timed steps per run
  bool verbose = true;                          // progress lines on stderr
  std::string settled_cache;  // directory for settled-bed checkpoints (empty: settle every run)
};

// The case names that exist.
std::vector<std::string> benchCaseNames();
// Runs the cases, printing one line per case and thread count to `out`.
void runBench(const BenchOptions& options, std::ostream& out);

}  // namespace graintwin::bench
