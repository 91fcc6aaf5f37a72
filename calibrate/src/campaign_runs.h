// Private to calibrate/: the runs of a campaign as twin tasks, shared by the calibration loop
// (campaign.cpp) and the sensitivity study (sensitivity_study.cpp).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "graintwin/calibrate/campaign.h"
#include "graintwin/calibrate/parameter_space.h"

namespace graintwin::calibrate::detail {

// The spec's parameters as a space (linear or log scales).
ParameterSpace spaceOf(const CampaignSpec& spec);

// CALIB_DIR/runs/NNNN, run `id`'s folder.
std::string runFolder(const std::string& dir, int id);

// The twin command of recording `rec` (named `rec_name`) for `run`.
SimulationTask taskFor(const CampaignSpec& spec, const CampaignOptions& o, const std::string& dir,
                       const CampaignRun& run, size_t rec, const std::string& rec_name);

// Runs `runs` (all recordings of each) and records each in the store as it completes, with a
// progress line per run.
void execute(const std::vector<CampaignRun>& runs, const CampaignSpec& spec, const std::string& dir,
             RunExecutor& executor, CampaignStore& store, const CampaignOptions& o);

// CALIB_DIR/campaign.json: a new store, or with options.resume the one there (a resume with no
// store: the campaign was stopped before its first proposal, and starts). InputError for a store
// there without resume, or of another campaign.
CampaignStore openStore(const CampaignSpec& spec, const std::string& directory,
                        RunExecutor& executor, const CampaignOptions& options);

// A pending run at the unit point `unit`, its values and seed (runSeed) filled in.
CampaignRun newRun(const CampaignSpec& spec, const ParameterSpace& space, int id, int batch,
                   RunPurpose purpose, const Eigen::VectorXd& unit);

}  // namespace graintwin::calibrate::detail
