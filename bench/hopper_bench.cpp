#include "hopper_bench.h"

#include <chrono>
#include <iostream>

#include "graintwin/sim/rigs/hopper_run.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::bench {

namespace {

void describe(const sim::rigs::HopperOutcome& r) {
  const signals::DischargeResult& d = r.discharge;
  std::cerr << "hopper20k: fill " << r.fill.density << " kg/m^3 to " << r.fill.fill_height * 1e3
            << " mm in " << r.fill_wall_time << " s wall (gate at t = " << r.gate_time
            << " s); discharge " << r.discharge_wall_time << " s wall, ended "
            << (r.discharge_ended ? "yes" : "no") << " at t = " << r.end_time << " s; arrival "
            << d.arrival_time << " s, discharged " << d.discharged_mass << " kg, 5-95 % in "
            << d.discharge_time << " s, " << d.mass_flow_rate << " kg/s; drained "
            << r.drained.angle * 57.29578 << " deg; left in hopper " << r.mass.in_hopper
            << ", on platform " << r.mass.on_platform << ", lost " << r.mass.lost << "\n";
}

}  // namespace

void runHopperBench(const BenchOptions& o, std::ostream& out) {
  const std::string root = GRAINTWIN_SOURCE_DIR;
  auto in = sim::rigs::loadRigInputs(
      root + "/datasets/rigs/hopper-40mm.toml", root + "/datasets/materials/washed-coal-dry.toml",
      {"mu_r=0.05", "snapshot_interval_s=0"}, sim::rigs::readHopperRig);
  for (int threads : o.threads) {
    in.rig.threads = threads;
    const sim::rigs::HopperScene scene = sim::rigs::buildHopperScene(in.rig, in.material);
    if (o.verbose)
      std::cerr << "hopper20k: pouring " << scene.fill_count << " spheres, dt " << scene.def.dt
                << " s\n";
    const auto t0 = std::chrono::steady_clock::now();
    sim::rigs::HopperObserver progress;
    progress.every = 50000;
    if (o.verbose)
      progress.progress = [](const sim::Simulation& s, sim::rigs::HopperPhase phase) {
        std::cerr << "hopper20k: " << (phase == sim::rigs::HopperPhase::fill ? "fill" : "discharge")
                  << " t = " << s.time() << " s, step " << s.stepCount() << "\n";
      };
    const sim::rigs::HopperOutcome r = sim::rigs::runHopper(scene, in.rig, progress);
    BenchResult b;
    b.name = "hopper20k";
    b.particles = r.particles;
    b.threads = threads;
    b.steps = r.steps;
    b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    b.peak_rss_mb = peakRssMb();
    if (o.verbose) describe(r);
    out << formatBenchLine(b) << std::endl;
  }
}

}  // namespace graintwin::bench
