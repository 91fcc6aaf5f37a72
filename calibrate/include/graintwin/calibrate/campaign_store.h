// The campaign store, CALIB_DIR/campaign.json: the single source of truth of a campaign. Every
// proposed parameter set is written before it runs (status "pending") and every finished run
// with its observables as it ends, each time by an atomic rename, so that `kill -9` at any
// moment leaves a store a resume replays: finished runs are kept, pending ones run again with
// the same parameters and seed, and the proposals after them are the same (they depend only on
// the finished batches and the campaign's seed).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace graintwin::calibrate {

// One observable of one recording as a twin run measured it.
struct ObservableValue {
  double simulation = 0;   // the simulated quantity, in `unit`
  double experiment = 0;   // the recording's, in `unit`
  double uncertainty = 0;  // the recording's measurement uncertainty (1 sigma), in `unit`; > 0
  std::string unit;        // "deg", "mm", "kg/m^3", "s", "kg/s", "-"
};

// The observables of one recording in one run, by key (observables.md keys).
struct RecordingResult {
  std::string recording;                          // as in the spec
  std::map<std::string, ObservableValue> values;  // key -> value
  double wall_time = 0;                           // s, this simulation (twin) wall clock
};

enum class RunStatus { pending, done, failed };
enum class RunPurpose { start, proposal, replicate };

struct CampaignRun {
  int id = 0;                   // 0-based, in proposal order
  int batch = 0;                // proposals made together (the start design is batch 0)
  RunPurpose purpose = RunPurpose::start;
  std::vector<double> unit;     // the point in the unit cube, one per parameter
  std::vector<double> values;   // the parameters in their own units (spec order)
  std::uint64_t seed = 0;       // run.seed of every recording's simulation
  RunStatus status = RunStatus::pending;
  std::vector<RecordingResult> results;  // one per recording when done
  std::string message;                   // why it failed
};

class CampaignStore {
 public:
  // A new store for a campaign with `fingerprint` (campaignFingerprint), `batch` parameter sets
  // per proposal.
  CampaignStore(std::string path, std::string fingerprint, int batch);
  // Reads `path`; throws InputError when it is damaged or its fingerprint differs (the text
  // says which line of the campaign changed).
  static CampaignStore load(const std::string& path, const std::string& fingerprint);

  // Appends runs (pending) and writes the store.
  void propose(const std::vector<CampaignRun>& runs);
  // Records a finished run (done or failed) and writes the store.
  void finish(const CampaignRun& run);
  // Records the campaign's end (best point, reason), written into the store.
  void close(const std::string& reason);

  const std::vector<CampaignRun>& runs() const { return runs_; }
  std::vector<CampaignRun> pending() const;
  int batchSize() const { return batch_; }
  int nextBatch() const;
  bool closed() const { return !end_reason_.empty(); }
  const std::string& endReason() const { return end_reason_; }
  const std::string& path() const { return path_; }

 private:
  void write() const;
  std::string path_, fingerprint_;
  int batch_ = 1;
  std::vector<CampaignRun> runs_;
  std::string end_reason_;
};

const char* runStatusName(RunStatus s);
const char* runPurposeName(RunPurpose p);

}  // namespace graintwin::calibrate
