// What a calibration campaign is asked to do (docs/calibrate.md): the recordings fitted jointly,
// the start material, the free parameters with their ranges, the budget and how the runs are
// spread over the machine. Read from the command line (`--param KEY=LO:HI[:log]`) or from a
// campaign file (CAMPAIGN.toml), validated in one place.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace graintwin::calibrate {

// One free parameter: a material (or rig) key that `graintwin twin --set` accepts.
struct ParameterRange {
  std::string key;    // dotted key, e.g. "particle_particle.rolling_friction" (short names too)
  double lo = 0;      // lower bound, in the key's own unit
  double hi = 0;      // upper bound, > lo
  bool log = false;   // sampled and modelled in log(value) (needs lo > 0)
  std::string where;  // for messages: "--param 2" or "campaign.toml:14"
};

// What the campaign's runs are for.
enum class CampaignMode {
  calibrate,    // find the parameters (campaign.h)
  sensitivity,  // measure how each parameter moves each observable (sensitivity_study.h)
};

struct CampaignSpec {
  CampaignMode mode = CampaignMode::calibrate;
  std::vector<std::string> recordings;  // experiment folders or .h5 records (absolute paths)
  std::string material;                 // START.toml (absolute path)
  std::vector<ParameterRange> parameters;
  std::vector<std::string> fixed;  // --set key=value applied to every run (not calibrated)
  std::string rig;                 // --rig for every recording ("" = the twin's choice)
  std::string rigs_dir;            // --rigs-dir ("" = the twin's default)
  std::string tolerances;          // --tolerances ("" = compare's defaults)
  int budget = 40;                 // simulations, replicates included (runs x recordings)
  int start_runs = 0;              // parameter sets of the space-filling start; 0: 2^k >= 3 d + 1
  int replicates = 3;              // seeds at the best point that measure the run-to-run scatter
                                   //   (sensitivity: seeds at every design point, >= 2)
  int jobs = 0;                    // simulations at once; 0: the cores
  int batch = 0;                   // parameter sets proposed together; 0: as many as jobs run
                                   //   at once (fixed when the campaign starts: resumed with
                                   //   other --jobs, or under MPI, the proposals are the same)
  int threads = 0;                 // OpenMP threads per simulation; 0: cores / jobs (at least 1)
  std::uint64_t seed = 1;          // proposals and run seeds derive from it
  std::string source;              // the campaign file, or "command line"
};

// "KEY=LO:HI" or "KEY=LO:HI:log" (the --param syntax). `where` names the argument in errors.
ParameterRange parseParameterArgument(const std::string& text, const std::string& where);

// A campaign file: [campaign] recordings, material, budget, seed, jobs, threads, start_runs,
// replicates, rig, rigs_dir, tolerances, fixed; [[parameter]] key, min, max, scale. Relative
// paths are relative to the file. Unknown keys are refused with their line.
CampaignSpec loadCampaignFile(const std::string& path);

// Checks what can be checked without the recordings: at least one recording and parameter,
// distinct keys, lo < hi (finite), log ranges positive, a budget that holds the start design
// and the replicates. Throws InputError naming the field.
void checkCampaignSpec(const CampaignSpec& spec);

// Parameter sets of a sensitivity study: the centre of the ranges and, for each parameter, its
// two ends with the others at the centre (1 + 2 d), each run with spec.replicates seeds.
int sensitivityPoints(const CampaignSpec& spec);

// The start design's size when spec.start_runs is 0: the smallest power of two >= 3 d + 1, at
// least 4, for d parameters (the Calibrator's default).
int startRunsFor(const CampaignSpec& spec);

// Simulations per parameter set (one per recording).
inline int simulationsPerRun(const CampaignSpec& spec) {
  return static_cast<int>(spec.recordings.size());
}

// A stable text of everything that changes the campaign's results (not jobs or threads:
// results do not depend on them). A store written for another fingerprint is refused.
std::string campaignFingerprint(const CampaignSpec& spec);

}  // namespace graintwin::calibrate

namespace graintwin::calibrate {

// The spec as a campaign file (absolute paths), which loadCampaignFile reads back to the same
// spec: CALIB_DIR/campaign.toml, what `--resume CALIB_DIR` continues.
std::string campaignFileText(const CampaignSpec& spec);

}  // namespace graintwin::calibrate
