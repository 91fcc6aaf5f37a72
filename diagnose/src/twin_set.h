// The twins of one material against every recording of a campaign: one `graintwin twin` each,
// with a seed of its own, in DIAG_DIR/<folder>/twins/<recording>/; a twin whose metrics.json is
// there already (a resumed diagnosis) is not run again.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "graintwin/calibrate/campaign.h"
#include "graintwin/calibrate/run_executor.h"
#include "graintwin/diagnose/diagnosis.h"

namespace graintwin::diagnose {

struct TwinRequest {
  const calibrate::CampaignSpec* spec = nullptr;      // recordings, rig, tolerances, fixed keys
  const calibrate::CampaignResult* result = nullptr;  // its calibrated rig keys
  std::string material;                               // absolute path of the material twinned
  std::string folder;                                 // relative to DIAG_DIR
  std::uint64_t seed = 1;                             // recording k's twin runs seed + k
};

// Runs the missing twins and reads them all; residuals and gap against `targets`. `twins`
// counts the twins read (run now or by an earlier, resumed call), `wall_time` adds the seconds
// of those run now.
TwinSet runTwinSet(const TwinRequest& request, const std::string& directory,
                   const std::vector<calibrate::Target>& targets, calibrate::RunExecutor& executor,
                   const DiagnosisOptions& options, int& twins, double& wall_time);

}  // namespace graintwin::diagnose
