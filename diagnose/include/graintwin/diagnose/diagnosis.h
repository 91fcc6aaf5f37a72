// A diagnosis (docs/diagnose.md): calibrate the model, twin its best set, test whether the gap
// left is noise (adequacy.h); if not, read where it disagrees (signature.h), rank the effect
// library's candidates by that signature (effect_library.h), calibrate each plausible one
// together with the model's parameters, score each by its twin's gap plus twice its added
// parameters (Akaike's criterion with known variances: -2 ln L = chi-square + const), name the
// winner (or the effects it cannot be told from), add it, and go round again while an effect
// still helps. Every campaign is a calibrate campaign in its own folder, every twin a folder
// with its metrics.json: a diagnosis killed at any moment and resumed replays them and ends the
// same.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "graintwin/calibrate/campaign.h"
#include "graintwin/calibrate/run_executor.h"
#include "graintwin/diagnose/adequacy.h"
#include "graintwin/diagnose/diagnosis_spec.h"
#include "graintwin/diagnose/effect_library.h"
#include "graintwin/diagnose/signature.h"

namespace graintwin::diagnose {

// The twins of one material, one per recording.
struct TwinSet {
  std::string material;                            // the material.toml twinned
  std::vector<std::string> reports;                // each twin's report.html, relative to DIAG_DIR
  std::vector<calibrate::RecordingResult> values;  // its observables (empty when it failed)
  std::vector<Residual> residuals;  // against the baseline's targets (the gap's sigmas)
  double gap = 0;                   // sum z^2 over `residuals`
};

struct CandidateResult {
  Candidate candidate;      // the effect, its change, its signature match
  bool calibrated = false;  // false: not tried (`skipped` says why)
  std::string skipped;      // "not plausible", "beyond --candidates", "budget", ...
  std::string directory;    // relative to DIAG_DIR
  calibrate::CampaignSpec spec;
  calibrate::CampaignResult campaign;
  TwinSet twin;              // of its calibrated material
  int added_parameters = 0;  // its new free parameters
  double criterion = 0;      // AIC: twin gap + 2 x added parameters
  std::string strength_key;  // its first new parameter ("" for the shape)
  double strength = 0, strength_lo = 0, strength_hi = 0;  // posterior median, 95 % interval
};

struct Round {
  int index = 1;                            // 1-based
  std::string start_material;               // the calibrated material the round starts from
  TwinSet before;                           // its twins
  Adequacy adequacy;                        // of `before`
  Signature signature;                      // of `before`
  std::vector<CandidateResult> candidates;  // the library's ranking (applicable first)
  int winner = -1;                          // index into candidates; -1: none helps
  std::vector<int> not_separable;           // others whose criterion ties the winner's
  std::string separating;                   // what recording would tell the tied ones apart
  std::string verdict;                      // the round's outcome in words
};

struct DiagnosisResult {
  calibrate::CampaignSpec baseline_spec;
  calibrate::CampaignResult baseline;
  std::vector<Round> rounds;
  std::string verdict;                   // "no missing effect", "missing effect", "not separable",
                                         //   "no candidate closes the gap"
  std::string verdict_text;              // in words, with the evidence
  std::vector<std::string> named;        // effect ids added, in order
  double gap_before = 0, gap_after = 0;  // sum z^2: the baseline's twins, the final material's
  std::string final_material;            // DIAG_DIR/material.toml's source (relative path)
  TwinSet final_twins;
  int simulations = 0;       // the campaigns' (twins not counted)
  int twin_simulations = 0;  // twins of the diagnosis (resumed ones included)
  double wall_time = 0;  // s, the campaigns' simulations and the twins this call ran, summed
  bool stopped = false;
};

struct DiagnosisOptions {
  bool resume = false;
  std::function<void(const std::string&)> progress;
  std::function<bool()> stop;
  int threads_per_run = 1;
};

DiagnosisResult runDiagnosis(const DiagnosisSpec& spec, const std::string& directory,
                             calibrate::RunExecutor& executor, const DiagnosisOptions& options);

}  // namespace graintwin::diagnose
