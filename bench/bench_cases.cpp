#include "bench_cases.h"

#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "bed_csv.h"
#include "graintwin/core/error.h"
#include "graintwin/core/state_hash.h"
#include "hopper_bench.h"
#include "settle_bed.h"
#include "slump_bench.h"

namespace graintwin::bench {

using namespace sim;

std::string formatBenchLine(const BenchResult& r) {
  char contacts[64] = "contacts=- coordination=-";
  if (r.contacts >= 0)
    std::snprintf(contacts, sizeof contacts, "contacts=%lld coordination=%.2f", r.contacts,
                  r.coordination());
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "case=%s particles=%zu threads=%d steps=%lld seconds=%.3f "
                "particle_steps_per_s_per_core=%.0f peak_rss_mb=%.1f %s",
                r.name.c_str(), r.particles, r.threads, static_cast<long long>(r.steps), r.seconds,
                r.per_core(), r.peak_rss_mb, contacts);
  return buf;
}

double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux reports KiB
}

std::vector<std::string> benchCaseNames() {
  return {"settle10k", "settle20k", "settle100k", "clumps10k",     "single10k", "dense10k",
          "mesh5k",    "memory",    "slump60",    "slump60clumps", "hopper20k"};
}

namespace {

// CPU time [s] the process has used so far, all threads together.
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// Hash of what the state hash leaves out but a settled bed depends on: the particles' radii and
// masses and the bodies' masses and principal moments (a build that computes a shape's moments
// otherwise starts from the same positions and velocities).
std::string massPropertiesHash(const Simulation& s) {
  StateHash h;
  const ParticleArrays& p = s.particles();
  h.add(p.radius);
  h.add(p.mass);
  const ClumpBodies& B = s.bodies();
  h.add(B.mass);
  for (int c = 0; c < 3; ++c) h.add(std::span<const double>(B.inv_inertia.column(c), B.size()));
  return h.hex();
}

// Settles the bed, or loads it from the cache directory where an earlier run left it: the
// checkpoint's fingerprint is the case name, the engine's state hash before settling and the
// mass properties, so a changed scene or engine build that starts differently settles afresh.
void settleOrLoad(Simulation& s, const std::string& name, const BenchOptions& o) {
  const std::string fingerprint =
      "bench " + name + " " + s.stateHash().hex() + " " + massPropertiesHash(s);
  const std::filesystem::path file =
      o.settled_cache.empty() ? std::filesystem::path{}
                              : std::filesystem::path(o.settled_cache) / (name + ".ckpt");
  if (!file.empty() && std::filesystem::exists(file)) {
    try {
      s.loadCheckpoint(file.string(), fingerprint);
      if (o.verbose) std::cerr << name << ": settled bed loaded from " << file << "\n";
      return;
    } catch (const std::exception& e) {
      if (o.verbose) std::cerr << name << ": cache not used (" << e.what() << "), settling\n";
    }
  }
  if (o.verbose) std::cerr << name << ": settling " << s.particles().size() << " spheres\n";
  settle(s, o.verbose);
  if (!file.empty()) {
    std::filesystem::create_directories(file.parent_path());
    s.saveCheckpoint(file.string(), fingerprint);
  }
}

BenchResult timeInPlace(const std::string& name, Simulation& s, int threads, std::int64_t steps);

// On a machine shared with other work the wall time overstates the cost; the CPU time per
// particle-step and thread, on stderr, is the figure to compare there (one thread: the same as
// the line's on a quiet machine; more threads: it includes their waits).
void reportCpuTime(const BenchResult& r, const BenchOptions& o) {
  if (!o.verbose) return;
  std::cerr << r.name << ": " << r.threads << " thread(s), " << r.cpu_seconds << " s of CPU, "
            << r.particles * static_cast<double>(r.steps) / r.cpu_seconds
            << " particle-steps per CPU second\n";
}

// Times a copy, so that every thread count starts from the same settled state.
BenchResult timeSteps(const std::string& name, const Simulation& settled, int threads,
                      std::int64_t steps) {
  Simulation s = settled;
  return timeInPlace(name, s, threads, steps);
}

BenchResult timeInPlace(const std::string& name, Simulation& s, int threads, std::int64_t steps) {
  s.setThreads(threads);
  s.step();  // warm caches
  const double cpu0 = processCpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < steps; ++k) s.step();
  const auto t1 = std::chrono::steady_clock::now();
  BenchResult r;
  r.cpu_seconds = processCpuSeconds() - cpu0;
  r.name = name;
  r.particles = s.particles().size();
  r.threads = threads;
  r.steps = steps;
  r.seconds = std::chrono::duration<double>(t1 - t0).count();
  r.peak_rss_mb = peakRssMb();
  r.contacts = static_cast<long long>(s.contactCount());
  return r;
}

void runSettle(const std::string& name, SimulationDef def, const BenchOptions& o,
               std::ostream& out) {
  def.threads = 0;
  Simulation s(def);
  settleOrLoad(s, name, o);
  if (o.verbose)
    std::cerr << name << ": settled at t = " << s.time() << " s, " << s.contactCount()
              << " contacts, " << s.neighbors().pairSlots() << " pair slots, "
              << s.neighbors().builds << " list builds\n";
  for (int t : o.threads) {
    const BenchResult r = timeSteps(name, s, t, o.steps);
    out << formatBenchLine(r) << std::endl;
    reportCpuTime(r, o);
  }
}

// The dense bed of bench/data/dense-bed-10k.csv as it is (no settling, no contact history at
// the start), with settle10k's material and walls: the LIGGGHTS comparison's workload.
void runDenseBed(const std::string& name, const BenchOptions& o, std::ostream& out) {
  const std::string file = std::string(GRAINTWIN_SOURCE_DIR) + "/bench/data/dense-bed-10k.csv";
  Simulation s(denseBedDef(readBedCsv(file)));
  if (o.verbose)
    std::cerr << name << ": " << s.particles().size() << " spheres loaded from " << file << ", "
              << s.contactCount() << " contacts, " << s.neighbors().pairSlots() << " pair slots\n";
  for (int t : o.threads) {
    const BenchResult r = timeSteps(name, s, t, o.steps);
    out << formatBenchLine(r) << std::endl;
    reportCpuTime(r, o);
  }
}

// 5,000 spheres tumbling in an 84 mm x 40 mm drum turning at 30 rpm: the drum as the STL-sized
// mesh of datasets/meshes/drum-84mm.stl (2,048 triangles) or as analytic walls, same scene.
void runDrum(const std::string& name, bool mesh, const BenchOptions& o, std::ostream& out) {
  Simulation s(drumDef(5000, mesh));
  if (o.verbose) std::cerr << name << ": " << s.particles().size() << " spheres, spinning up\n";
  s.run(0.3);  // falls into a tumbling bed
  if (o.verbose)
    std::cerr << name << ": t = " << s.time() << " s, " << s.contactCount() << " contacts, "
              << s.neighbors().builds << " list builds\n";
  for (int t : o.threads) out << formatBenchLine(timeSteps(name, s, t, o.steps / 2)) << std::endl;
}

// Peak memory of dense beds of 10,000 and 100,000 spheres (built, not settled: a dense lattice
// at 1.02 d has as many list entries per sphere as a settled bed); the difference per sphere is
// the engine's memory per particle.
void runMemory(const BenchOptions& o, std::ostream& out) {
  double previous = peakRssMb();
  for (size_t n : {size_t{10000}, size_t{100000}}) {
    SimulationDef def = settleBedDef(n, 0.1 * std::sqrt(n / 10000.0));
    def.fills[0].velocity_jitter = 0;
    def.fills[0].spacing_factor = 1.02;  // the region, sized for a looser lattice, holds it
    Simulation s(def);
    // Timed in place: a copy would double the footprint being measured.
    const BenchResult r = timeInPlace("memory" + std::to_string(n / 1000) + "k", s, 1, 200);
    out << formatBenchLine(r) << std::endl;
    if (o.verbose)
      std::cerr << "memory: " << n << " spheres, " << s.neighbors().pairSlots()
                << " pair slots, list bytes " << s.neighbors().bytes() << ", peak rss grew "
                << r.peak_rss_mb - previous << " MiB\n";
    previous = r.peak_rss_mb;
  }
}

}  // namespace

void runBench(const BenchOptions& o, std::ostream& out) {
  for (const auto& c : o.cases) {
    if (c == "settle10k") {
      runSettle(c, settleBedDef(10000, 0.1), o, out);
    } else if (c == "settle20k") {
      // As many spheres as clumps10k has members, in the same box: its rate per sphere-step is
      // the sphere's cost at the clump bed's size (twice the data of settle10k in the caches).
      runSettle(c, settleBedDef(20000, 0.1), o, out);
    } else if (c == "clumps10k") {
      // 10,000 two-sphere clumps: the line counts member spheres, so its rate compares with
      // settle10k per member-step.
      runSettle(c, clumpBedDef(10000, 0.1), o, out);
    } else if (c == "single10k") {
      // settle10k's bed, each sphere a one-member clump: against settle10k, the clump
      // integration's own cost per member-step (bodies' drift, members' move, force sums, finish).
      runSettle(c, singleSphereClumpBedDef(10000, 0.1), o, out);
    } else if (c == "dense10k") {
      runDenseBed(c, o, out);
    } else if (c == "mesh5k") {
      runDrum("mesh5k", true, o, out);
      runDrum("drum5k_analytic", false, o, out);
    } else if (c == "memory") {
      runMemory(o, out);
    } else if (c == "slump60") {
      runSlumpBench(o, out);
    } else if (c == "slump60clumps") {
      runSlumpClumpBench(o, out);
    } else if (c == "hopper20k") {
      runHopperBench(o, out);
    } else if (c == "settle100k") {
      // Same bed, ten times the particles in a box of sqrt(10) the side: the same depth.
      runSettle(c, settleBedDef(100000, 0.1 * std::sqrt(10.0)), o, out);
    } else {
      std::string list;
      for (const auto& n : benchCaseNames()) list += (list.empty() ? "" : ", ") + n;
      GT_INPUT_ERROR((InputLocation{"", 0, 0, "--case"}),
                     "unknown bench case '" + c + "'; known: " + list);
    }
  }
}

}  // namespace graintwin::bench
