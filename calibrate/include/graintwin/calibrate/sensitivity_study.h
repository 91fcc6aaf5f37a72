// A sensitivity study (`graintwin calibrate --sensitivity`, docs/calibrate.md "Sensitivity"):
// how each parameter moves each observable, measured rather than read off a surrogate. The
// design is one parameter at a time: the centre of the ranges (the middle of each range, in
// log for a log range) and each parameter at its two ends with the others at the centre,
// 1 + 2 d points, each run with R seeds (spec.replicates). The same store, executors and
// resume as a calibration (campaign_store.h): killed and resumed, it ends with the same table.
//
// For each observable of each recording (the twin's simulated value) and each parameter:
//   change = mean(high end) - mean(low end) over the seeds,
//   its 95 % interval change +- t_0.975(nu) s sqrt(1/n_hi + 1/n_lo),
// s the observable's run-to-run scatter pooled over all points (nu = sum of (n - 1)): the
// parameter moves the observable when the interval excludes 0. Then the seed's seven trends
// (shared/reference/rigs.md) are checked where the study's parameters and observables test
// them, each marked reproduced, not reproduced or not tested, with its evidence.
#pragma once

#include <string>
#include <vector>

#include "graintwin/calibrate/campaign.h"

namespace graintwin::calibrate {

// One observable against one parameter.
struct SensitivityEffect {
  std::string observable;    // "<recording>.<metric key>", as the campaign's targets
  std::string unit;          // the observable's unit ("deg", "mm", "kg/m^3", ...)
  size_t parameter = 0;      // index into spec.parameters
  double low = 0, high = 0;  // the parameter's ends (its own unit)
  double low_mean = 0;       // the observable's mean over the seeds at the low end (`unit`)
  double high_mean = 0;      // at the high end (`unit`)
  double centre_mean = 0;    // at the centre (`unit`)
  double change = 0;         // high_mean - low_mean (`unit`)
  double change_lo95 = 0;    // the change's 95 % interval (`unit`)
  double change_hi95 = 0;
  double scatter = 0;             // pooled run-to-run standard deviation (`unit`)
  double degrees_of_freedom = 0;  // of the pooled scatter (-)
  bool moves = false;             // the interval excludes 0
  // change / |centre_mean| (-): comparable across observables; NaN when the centre is 0.
  double relative_change = 0;
};

// One of the seed's trends, as this study sees it.
struct TrendCheck {
  int number = 0;        // 1 .. 7, as in rigs.md
  std::string claim;     // the seed's words
  std::string status;    // "reproduced", "not reproduced", "not tested"
  std::string evidence;  // the figures behind the status, or what a test would need
};

struct SensitivityResult {
  std::vector<CampaignRun> runs;           // every run of the store
  std::vector<SensitivityEffect> effects;  // observable-major, parameters in spec order
  std::vector<TrendCheck> trends;          // the seed's seven
  int simulations = 0;                     // simulations run
  double wall_time = 0;                    // s, the simulations' wall clocks summed
  bool stopped = false;                    // ended by a stop request (resume to go on)
};

// Runs (or resumes) the study of `spec` (mode sensitivity) in `directory`.
SensitivityResult runSensitivity(const CampaignSpec& spec, const std::string& directory,
                                 RunExecutor& executor, const CampaignOptions& options);

// The effects and trends of a study's finished runs (exposed for tests): every run done or
// failed, a point with fewer than one done run leaves its effects out.
void analyseSensitivity(const CampaignSpec& spec, SensitivityResult& result);

// The seed's trends from the effects (exposed for tests).
std::vector<TrendCheck> seedTrends(const CampaignSpec& spec,
                                   const std::vector<SensitivityEffect>& effects);

// What an observable is, in words: "slump-a: pile height" for "slump-a.pile_height_error_rel"
// (the twin's metric key names the comparison; the study measures the simulated quantity).
std::string observableQuantity(const std::string& observable);

// CALIB_DIR/sensitivity.json and report.html of a study.
std::string sensitivityJson(const CampaignSpec& spec, const SensitivityResult& result);
std::string sensitivityReportHtml(const CampaignSpec& spec, const SensitivityResult& result);

}  // namespace graintwin::calibrate
