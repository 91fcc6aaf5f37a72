// A calibration campaign (docs/calibrate.md), the ask/tell loop over the store:
//  1. the start design: scrambled Sobol' points of the parameters' unit cube, one seed each;
//  2. the run-to-run scatter: replicates of the best start point with other seeds; each
//     observable's sample standard deviation there is its scatter (the fit never chases it);
//  3. batches of proposals (expected improvement of a Gaussian-process surrogate of the log
//     misfit, kriging believer for the batch) until the budget is spent or the largest expected
//     gain is below a tenth of the misfit's own run-to-run scatter;
//  4. the posterior from one GP per observable (MCMC), the best estimate, 95 % intervals,
//     correlations, and the identifiability verdicts.
// Every step reads the store and only the store, so a killed campaign resumed, or the same
// campaign run by other executors (--jobs, MPI), ends with the same result.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "graintwin/calibrate/campaign_spec.h"
#include "graintwin/calibrate/campaign_store.h"
#include "graintwin/calibrate/identifiability.h"
#include "graintwin/calibrate/objective.h"
#include "graintwin/calibrate/posterior.h"
#include "graintwin/calibrate/run_executor.h"

namespace graintwin::calibrate {

struct CampaignOptions {
  bool resume = false;                       // continue CALIB_DIR/campaign.json
  std::function<void(const std::string&)> progress;  // one line per event (may be empty)
  std::function<bool()> stop;                // polled; true: end after killing the runs
  std::string program;                       // the graintwin executable for the runs
  int threads_per_run = 1;                   // --threads of each simulation
};

struct CampaignResult {
  std::vector<Target> targets;       // per recording and observable, with the scatter
  std::vector<CampaignRun> runs;     // every run of the store
  int best_run = -1;                 // the finished run of smallest misfit
  std::vector<double> misfit;        // per run (NaN when not done)
  Posterior posterior;               // over the parameters
  Sensitivities sensitivities;       // at the posterior median
  std::vector<Verdict> verdicts;     // identifiability; empty: every parameter pinned down
  std::string end_reason;            // "budget", "expected gain below the scatter", "stopped"
  int simulations = 0;               // simulations run (replicates included)
  double wall_time = 0;              // s, sum of the simulations' wall clocks
  bool stopped = false;              // ended by a stop request (resume to go on)
};

// Runs (or resumes) the campaign in `directory` with `executor`. Throws InputError for a store
// of another campaign, or an existing store without `resume`.
CampaignResult runCampaign(const CampaignSpec& spec, const std::string& directory,
                           RunExecutor& executor, const CampaignOptions& options);

// The misfit of every run from the store's results and the targets (NaN for runs not done).
std::vector<double> runMisfits(const CampaignSpec& spec, const std::vector<CampaignRun>& runs,
                               const std::vector<Target>& targets);

// Short names of recordings: each one's file or folder stem, made unique.
std::vector<std::string> recordingNames(const std::vector<std::string>& recordings);

// The seed of run `id` of a campaign seeded `seed` (SplitMix64, kept below 2^31).
std::uint64_t runSeed(std::uint64_t seed, int id);

}  // namespace graintwin::calibrate
