// Everything `graintwin sim` writes into its output directory, kept consistent:
//   result.h5      snapshots, wall forces, observables, metadata (renamed in when complete)
//   vtk/           particles_<step>.vtp, walls_<step>.vtp, particles.pvd, walls.pvd
//   walls.csv      wall force and torque against time
//   summary.json   run facts; written last, so its presence means the rest is complete
// Each file appears complete or not at all (temporary name, then rename).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "graintwin/sim/output/result_writer.h"
#include "graintwin/sim/output/run_summary.h"
#include "graintwin/sim/output/vtk_writer.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

struct OutputOptions {
  bool vtk = true;  // write OUTDIR/vtk/
};

class RunOutputs {
 public:
  // Creates the directory (and vtk/) and opens result.h5's temporary file.
  RunOutputs(std::string directory, const Simulation& sim, const ResultMetadata& metadata,
             OutputOptions options = {});
  ~RunOutputs();

  // True when the snapshot interval says the current state is due (def.snapshot_interval).
  bool snapshotDue(const Simulation& sim) const;
  // Writes the current state (HDF5 and VTK) unless this step already has a snapshot.
  void snapshot(const Simulation& sim);
  // Writes walls.csv, completes and renames result.h5, then writes summary.json.
  void finish(const Simulation& sim, RunSummary summary);
  // After a failure: drops result.h5's temporary file and writes summary.json saying why.
  void abandon(RunSummary summary);

  size_t snapshots() const { return snapshots_; }
  const std::string& directory() const { return directory_; }
  std::string path(const std::string& name) const { return directory_ + "/" + name; }

 private:
  std::string directory_;
  std::unique_ptr<ResultWriter> result_;
  std::unique_ptr<VtkSeriesWriter> vtk_;
  size_t snapshots_ = 0;
  std::int64_t last_step_ = -1;
  double next_snapshot_ = 0;  // s
};

}  // namespace graintwin::sim
