#include "slump_bench.h"

#include <algorithm>
#include <chrono>
#include <iostream>

#include "graintwin/core/error.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/rigs/slump_run.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::bench {

namespace {

// Size scale of the seed's 4x that puts ~5,000 grains (spheres or volume-equivalent clumps)
// into the 60 mm tube filled to 150 mm.
constexpr const char* kSlumpSizeScale = "3.55";

// One slump from the first poured grain to the pile at rest, timed as one bench line.
void timeSlump(const std::string& name, sim::rigs::SlumpInputs in, const BenchOptions& o,
               std::ostream& out) {
  for (int threads : o.threads) {
    in.rig.threads = threads;
    const sim::rigs::SlumpScene scene = sim::rigs::buildSlumpScene(in.rig, in.material);
    if (o.verbose)
      std::cerr << name << ": pouring " << scene.fill_count
                << (in.material.shapes.empty() ? " spheres" : " clumps") << ", dt " << scene.def.dt
                << " s\n";
    const auto t0 = std::chrono::steady_clock::now();
    const sim::rigs::SlumpOutcome r = sim::rigs::runSlump(scene, in.rig);
    BenchResult b;
    b.name = name;
    b.particles = r.particles;
    b.threads = threads;
    b.steps = r.steps;
    b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    b.peak_rss_mb = peakRssMb();
    if (o.verbose)
      std::cerr << name << ": fill " << r.fill.density << " kg/m^3 to " << r.fill.fill_height * 1e3
                << " mm in " << r.fill_wall_time << " s wall (released at t = " << r.release_time
                << " s), pile " << r.pile.side.pile_height * 1e3 << " mm high at "
                << r.pile.side.angle_of_repose * 57.29578 << " deg, at rest "
                << (r.slump_at_rest ? "yes" : "no") << " at t = " << r.end_time << " s\n";
    out << formatBenchLine(b) << std::endl;
  }
}

}  // namespace

void runSlumpBench(const BenchOptions& o, std::ostream& out) {
  const std::string root = GRAINTWIN_SOURCE_DIR;
  timeSlump("slump60",
            sim::rigs::loadSlumpInputs(root + "/datasets/rigs/slump-60mm.toml",
                                       root + "/datasets/materials/washed-coal-dry.toml",
                                       {std::string("particles.size_scale=") + kSlumpSizeScale}),
            o, out);
}

void runSlumpClumpBench(const BenchOptions& o, std::ostream& out) {
  const std::string root = GRAINTWIN_SOURCE_DIR;
  sim::rigs::SlumpInputs in = sim::rigs::loadSlumpInputs(
      root + "/datasets/rigs/slump-60mm.toml", root + "/datasets/materials/washed-coal-dry.toml",
      {"particles.kind=clumps", "particles.size_scale=" + std::string(kSlumpSizeScale)});
  // Two-sphere clumps only (issue 4's case): the material's "pair" shape.
  std::erase_if(in.material.shapes, [](const auto& s) { return s.shape.members.size() != 2; });
  GT_ASSERT(!in.material.shapes.empty());
  timeSlump("slump60clumps", in, o, out);
}

}  // namespace graintwin::bench
