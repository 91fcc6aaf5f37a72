#include "bench_cases.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "graintwin/core/error.h"
#include "settle_bed.h"

namespace graintwin::bench {

using namespace sim;

std::string formatBenchLine(const BenchResult& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "case=%s particles=%zu threads=%d steps=%lld seconds=%.3f "
                "particle_steps_per_s_per_core=%.0f peak_rss_mb=%.1f",
                r.name.c_str(), r.particles, r.threads, static_cast<long long>(r.steps), r.seconds,
                r.per_core(), r.peak_rss_mb);
  return buf;
}

double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux reports KiB
}

std::vector<std::string> benchCaseNames() { return {"settle10k", "settle100k"}; }

namespace {

BenchResult timeSteps(const std::string& name, const Simulation& settled, int threads, std::int64_t steps) {
  Simulation s = settled;
  s.setThreads(threads);
  s.step();  // warm caches
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < steps; ++k) s.step();
  const auto t1 = std::chrono::steady_clock::now();
  BenchResult r;
  r.name = name;
  r.particles = s.particles().size();
  r.threads = threads;
  r.steps = steps;
  r.seconds = std::chrono::duration<double>(t1 - t0).count();
  r.peak_rss_mb = peakRssMb();
  return r;
}

void runSettle(const std::string& name, size_t particles, double side, const BenchOptions& o, std::ostream& out) {
  SimulationDef def = settleBedDef(particles, side);
  def.threads = 0;
  Simulation s(def);
  if (o.verbose) std::cerr << name << ": settling " << particles << " spheres\n";
  settle(s, o.verbose);
  if (o.verbose)
    std::cerr << name << ": settled at t = " << s.time() << " s, " << s.contactCount() << " contacts, "
              << s.neighbors().pairSlots() << " pair slots, " << s.neighbors().builds << " list builds\n";
  for (int t : o.threads) {
    const BenchResult r = timeSteps(name, s, t, o.steps);
    out << formatBenchLine(r) << std::endl;
  }
}

}  // namespace

void runBench(const BenchOptions& o, std::ostream& out) {
  for (const auto& c : o.cases) {
    if (c == "settle10k") {
      runSettle(c, 10000, 0.1, o, out);
    } else if (c == "settle100k") {
      // Same bed, ten times the particles in a box of sqrt(10) the side: the same depth.
      runSettle(c, 100000, 0.1 * std::sqrt(10.0), o, out);
    } else {
      std::string list;
      for (const auto& n : benchCaseNames()) list += (list.empty() ? "" : ", ") + n;
      GT_INPUT_ERROR((InputLocation{"", 0, 0, "--case"}), "unknown bench case '" + c + "'; known: " + list);
    }
  }
}

}  // namespace graintwin::bench
