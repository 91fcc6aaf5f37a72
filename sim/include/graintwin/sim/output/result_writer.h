// result.h5: particle snapshots, wall force histories, observables and run metadata of one
// simulation (layout in docs/outputs.md and docs/result-schema.md).
//
// The file is written under a temporary name beside the target while the run goes on
// (snapshots are appended as they come) and renamed onto the target by close(). A writer
// destroyed without close() (an exception, a blow-up) removes its temporary file, so the
// target name only ever holds a complete file.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "graintwin/core/time_series.h"
#include "graintwin/sim/output/run_summary.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

inline constexpr const char* kResultSchema = "graintwin.simulation-result";
inline constexpr int kResultSchemaVersion = 1;

// What /metadata records besides the definition itself.
struct ResultMetadata {
  std::string config_path;  // the config file as given ("" when built in code)
  std::string config_text;  // its text, verbatim
};

class ResultWriter {
 public:
  // Creates the temporary file and writes /metadata (definition as JSON, config verbatim).
  ResultWriter(std::string path, const SimulationDef& def, const ResultMetadata& metadata);
  ~ResultWriter();
  ResultWriter(const ResultWriter&) = delete;
  ResultWriter& operator=(const ResultWriter&) = delete;

  // Appends /particles/snapshots/<index, 6 digits> with the state and its time and step.
  void writeSnapshot(const Snapshot& snapshot, std::int64_t step);
  // /walls/<name>/{time, force, torque}, one group per wall then per mesh wall of `def`, in
  // the order of Simulation::wallForces().
  void writeWalls(const std::vector<WallForceHistory>& histories, const SimulationDef& def);
  // /observables/<key>: a scalar in the unit its key names (observables.md), with optional
  // numeric attributes in the same unit or named with theirs ("uncertainty", "fit_window_start_s").
  void writeObservable(const std::string& key, double value, const std::string& unit,
                       const std::map<std::string, double>& attributes = {});
  // /observables/<series.name>: a group (kind = "time_series") with datasets time (s) and
  // value (series.unit), as docs/record-schema.md lays out for experiments.
  void writeObservable(const TimeSeries& series);
  // /run: the run's facts as attributes (as in summary.json).
  void writeRun(const RunSummary& summary);
  // Flushes, closes and renames onto the target. Throws graintwin::Error on failure.
  void close();

  size_t snapshotCount() const { return snapshots_; }
  const std::string& path() const { return path_; }
  const std::string& tempPath() const;  // before close()

 private:
  struct Impl;
  std::string path_;
  std::unique_ptr<Impl> impl_;
  size_t snapshots_ = 0;
};

// The current UTC time as ISO 8601 ("2026-12-14T17:30:00Z").
std::string utcNow();

}  // namespace graintwin::sim
