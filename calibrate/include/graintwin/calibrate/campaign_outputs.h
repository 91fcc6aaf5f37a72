// What a finished campaign leaves in CALIB_DIR (docs/calibrate.md):
//   material.toml     the start material with the calibrated values, each with its 95 %
//                     interval in a comment
//   calibration.json  every run, the targets with their scatter, the posterior (estimates,
//                     intervals, correlations), the sensitivities and identifiability verdicts
//   report.html       convergence, traces, pairwise posterior maps, sensitivity table,
//                     verdicts, and links to the twins of the start and calibrated materials
// Each written atomically.
#pragma once

#include <string>

#include "graintwin/calibrate/campaign.h"
#include "graintwin/calibrate/twin_curves.h"

namespace graintwin::calibrate {

// The start material as TOML with the campaign's fixed material keys and `result`'s posterior
// medians set, each calibrated line commented with its interval. Keys that are not the
// material's (rig keys) are left out and listed in the header comment.
std::string calibratedMaterialToml(const CampaignSpec& spec, const CampaignResult& result);

std::string calibrationJson(const CampaignSpec& spec, const CampaignResult& result);

// The `key=value` overrides of `overrides` whose key is not the material's (rig keys): what a
// twin of material.toml still needs as --set.
std::vector<std::string> nonMaterialOverrides(const std::vector<std::string>& overrides);
// The calibrated rig keys (not the material's) at their posterior medians, as --set values.
std::vector<std::string> calibratedRigOverrides(const CampaignSpec& spec,
                                                const CampaignResult& result);

struct TwinLinks {
  std::vector<std::string> before, after;  // report.html paths per recording, relative to CALIB_DIR
  std::vector<RecordingResult> before_values, after_values;  // their observables (empty: failed)
  std::vector<TwinCurves> before_curves, after_curves;       // their compared curves
};

std::string calibrationReportHtml(const CampaignSpec& spec, const CampaignResult& result,
                                  const TwinLinks& twins);

}  // namespace graintwin::calibrate
