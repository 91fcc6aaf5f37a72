// What a diagnosis is asked to do (docs/diagnose.md): the model's own calibration (a calibrate
// campaign: the recordings, MODEL.toml, its free parameters, seed, jobs), the total budget of
// simulations, how many candidate effects each round calibrates, how many rounds, and the
// adequacy test's level. Written to DIAG_DIR/diagnose.toml and DIAG_DIR/baseline/campaign.toml
// when a diagnosis starts: what `graintwin diagnose --resume DIAG_DIR` continues.
#pragma once

#include <string>

#include "graintwin/calibrate/campaign_spec.h"

namespace graintwin::diagnose {

struct DiagnosisSpec {
  calibrate::CampaignSpec model;  // the baseline calibration; its budget is the baseline's share
  int budget = 120;               // simulations in all: the baseline and every candidate's
                                  //   campaign (replicates included; the twins not counted)
  int candidates = 3;             // plausible candidate effects calibrated per round, >= 1
  int rounds = 2;                 // at most this many effects added, one per round, >= 1
  double alpha = 0.01;            // adequacy test level: p below it means something is missing
};

// The share of the budget of one campaign (the baseline, or one candidate's):
// budget / (1 + candidates), rounded down.
int campaignShare(const DiagnosisSpec& spec);

// Checks the numbers (budget, candidates, rounds, alpha) and that the baseline's share holds
// its start design and replicates; throws InputError naming the option.
void checkDiagnosisSpec(const DiagnosisSpec& spec);

// DIAG_DIR/diagnose.toml: the [diagnose] table (budget, candidates, rounds, alpha).
std::string diagnosisFileText(const DiagnosisSpec& spec);
// Reads diagnose.toml back onto `spec` (its model read from baseline/campaign.toml already);
// unknown keys refused with their line.
void readDiagnosisFile(const std::string& path, DiagnosisSpec& spec);

}  // namespace graintwin::diagnose
