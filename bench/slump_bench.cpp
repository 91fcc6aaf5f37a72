#include "slump_bench.h"

#include <chrono>
#include <iostream>

#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/rigs/slump_run.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::bench {

void runSlumpBench(const BenchOptions& o, std::ostream& out) {
  const std::string root = GRAINTWIN_SOURCE_DIR;
  sim::rigs::SlumpInputs in = sim::rigs::loadSlumpInputs(
      root + "/datasets/rigs/slump-60mm.toml", root + "/datasets/materials/washed-coal-dry.toml",
      {"particles.size_scale=3.55"});
  for (int threads : o.threads) {
    in.rig.threads = threads;
    const sim::rigs::SlumpScene scene = sim::rigs::buildSlumpScene(in.rig, in.material);
    if (o.verbose)
      std::cerr << "slump60: pouring " << scene.fill_count << " spheres, dt " << scene.def.dt
                << " s\n";
    const auto t0 = std::chrono::steady_clock::now();
    const sim::rigs::SlumpOutcome r = sim::rigs::runSlump(scene, in.rig);
    BenchResult b;
    b.name = "slump60";
    b.particles = r.particles;
    b.threads = threads;
    b.steps = r.steps;
    b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    b.peak_rss_mb = peakRssMb();
    if (o.verbose)
      std::cerr << "slump60: fill " << r.fill.density << " kg/m^3 to " << r.fill.fill_height * 1e3
                << " mm in " << r.fill_wall_time << " s wall (released at t = " << r.release_time
                << " s), pile " << r.pile.side.pile_height * 1e3 << " mm high at "
                << r.pile.side.angle_of_repose * 57.29578 << " deg, at rest "
                << (r.slump_at_rest ? "yes" : "no") << " at t = " << r.end_time << " s\n";
    out << formatBenchLine(b) << std::endl;
  }
}

}  // namespace graintwin::bench
