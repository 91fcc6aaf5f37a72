// graintwin cor-search RIG --material MATERIAL [--target E] [--set ...] -o OUTDIR: the input CoR
// of the drop test's plate interaction that reproduces a measured effective CoR (cor_search.h),
// averaged over the rig's orientations; the search settings are the rig's [search] table.
#include <chrono>
#include <iostream>
#include <memory>

#include "commands.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/rigs/small_rig_observables.h"
#include "output_directory.h"
#include "small_rig_outputs.h"

namespace graintwin::app {

namespace {

using namespace sim;

struct CorSearchOptions {
  RigRunOptions run;  // rig, material, output, overrides, threads, vtk
  double target = 0;  // --target; 0: the rig's search.target_restitution
};

void runCorSearch(const CorSearchOptions& options) {
  const RigRunOptions& o = options.run;
  const OutputFolderLock lock = lockOutputFolder(o.output);  // one run per folder
  if (rigs::rigType(o.rig) != "drop")
    GT_INPUT_ERROR((InputLocation{o.rig, 0, 0, "rig.type"}),
                   "cor-search needs a drop test rig ([rig] type = \"drop\")");
  auto in = rigs::loadRigInputs(o.rig, o.material, o.overrides, rigs::readDropRig);
  printInputWarnings(in.sources.warnings);
  if (o.threads >= 0) in.rig.run.threads = o.threads;
  createOutputDirectory(o.output);
  const auto t0 = std::chrono::steady_clock::now();
  const rigs::CorSearchResult r = rigs::searchInputRestitution(in.rig, in.material, options.target);
  for (const rigs::DropSeries& d : r.evaluations)
    std::cerr << "cor-search: input " << d.input_restitution << " -> measured " << d.restitution
              << "\n";
  // The drops at the CoR found, for the snapshots and wall forces of result.h5.
  std::unique_ptr<Simulation> last;
  rigs::runDrops(in.rig, in.material, r.input_restitution, &last);
  SnapshotRecorder rec(o.output, o.vtk, 0);
  const rigs::RigObservables obs = rigs::corSearchObservables(in.rig, in.material, r);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeSmallRigOutputs({&o, &in.sources, "cor_search", in.rig.name, in.material.particle.name,
                        last.get(), &last->def(), &rec, wall, &obs,
                        std::to_string(r.evaluations.size()) + " evaluations, " +
                            (r.converged ? "converged" : "not converged")});
}

}  // namespace

void addCorSearchCommand(CLI::App& app) {
  auto options = std::make_shared<CorSearchOptions>();
  RigRunOptions& o = options->run;
  auto* cmd = app.add_subcommand(
      "cor-search",
      "Find the input CoR that reproduces a measured effective CoR in a drop test rig "
      "(datasets/rigs/drop-test.toml, docs/rigs.md) and write OUTDIR/summary.json, "
      "OUTDIR/result.h5");
  cmd->add_option("rig", o.rig, "drop test rig (TOML, [rig] type = \"drop\")")->required();
  cmd->add_option("--material", o.material, "material file (datasets/materials)")->required();
  cmd->add_option("-o,--output", o.output, "output directory (created if missing)")->required();
  cmd->add_option("--target", options->target,
                  "measured CoR to reproduce (default: the rig's search.target_restitution)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--set", o.overrides,
                  "override a rig or material value, key=value (docs/rigs.md); repeatable")
      ->allow_extra_args(false);
  cmd->add_option("--threads", o.threads, "OpenMP threads (0: all; default: the rig's)")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("!--no-vtk", o.vtk, "do not write OUTDIR/vtk/");
  cmd->callback([options] { runCorSearch(*options); });
}

}  // namespace graintwin::app
