#include "graintwin/sim/output/run_outputs.h"

#include <filesystem>

#include "graintwin/core/error.h"
#include "graintwin/sim/output/csv_writer.h"

namespace graintwin::sim {

RunOutputs::RunOutputs(std::string directory, const Simulation& sim, const ResultMetadata& metadata,
                       OutputOptions options)
    : directory_(std::move(directory)) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) throw Error("cannot create " + directory_ + ": " + ec.message(), GT_CODE_LOCATION);
  result_ = std::make_unique<ResultWriter>(path("result.h5"), sim.def(), metadata);
  if (options.vtk) vtk_ = std::make_unique<VtkSeriesWriter>(path("vtk"));
}

RunOutputs::~RunOutputs() = default;

bool RunOutputs::snapshotDue(const Simulation& sim) const {
  const double interval = sim.def().snapshot_interval;
  return interval > 0 && sim.time() + 0.5 * sim.dt() >= next_snapshot_;
}

void RunOutputs::snapshot(const Simulation& sim) {
  GT_ASSERT(result_);
  if (sim.stepCount() == last_step_) return;
  const Snapshot s = sim.snapshot();
  result_->writeSnapshot(s, sim.stepCount());
  if (vtk_)
    vtk_->write(s, sim.stepCount(), sim.walls(), sim.meshes(), sim.def().domain_min,
                sim.def().domain_max);
  ++snapshots_;
  last_step_ = sim.stepCount();
  const double interval = sim.def().snapshot_interval;
  if (interval > 0)
    while (next_snapshot_ <= sim.time() + 0.5 * sim.dt()) next_snapshot_ += interval;
}

void RunOutputs::finish(const Simulation& sim, RunSummary summary) {
  GT_ASSERT(result_);
  summary.snapshots = snapshots_;
  writeWallsCsv(path("walls.csv"), sim.wallForces());
  result_->writeWalls(sim.wallForces(), sim.def());
  result_->writeRun(summary);
  result_->close();
  result_.reset();
  writeSummary(path("summary.json"), summary);
}

void RunOutputs::abandon(RunSummary summary) {
  summary.snapshots = snapshots_;
  result_.reset();
  writeSummary(path("summary.json"), summary);
}

}  // namespace graintwin::sim
