#include "graintwin/diagnose/diagnosis_spec.h"

#include <sstream>

#include "graintwin/core/config.h"
#include "graintwin/core/error.h"

namespace graintwin::diagnose {

int campaignShare(const DiagnosisSpec& spec) {
  return spec.budget / (1 + spec.candidates);
}

void checkDiagnosisSpec(const DiagnosisSpec& spec) {
  auto refuse = [](const char* option, const std::string& message) {
    GT_INPUT_ERROR((InputLocation{"command line", 0, 0, option}), message);
  };
  if (spec.candidates < 1 || spec.candidates > 8)
    refuse("--candidates", "expected 1 to 8 candidate effects per round");
  if (spec.rounds < 1 || spec.rounds > 4) refuse("--rounds", "expected 1 to 4 rounds");
  if (!(spec.alpha > 0 && spec.alpha < 0.5))
    refuse("--alpha", "the adequacy test's level must lie in (0, 0.5), e.g. 0.01");
  calibrate::CampaignSpec baseline = spec.model;
  baseline.budget = campaignShare(spec);
  const int per_run = calibrate::simulationsPerRun(baseline);
  const int needed = (calibrate::startRunsFor(baseline) + baseline.replicates) * per_run;
  if (baseline.budget < needed)
    refuse("--budget", "a budget of " + std::to_string(spec.budget) +
                           " simulations gives each of "
                           "the 1 + " +
                           std::to_string(spec.candidates) + " campaigns " +
                           std::to_string(baseline.budget) +
                           ", which does not hold the baseline's " + std::to_string(needed) +
                           " start runs and replicates; give at least " +
                           std::to_string(needed * (1 + spec.candidates)));
  calibrate::checkCampaignSpec(baseline);
}

std::string diagnosisFileText(const DiagnosisSpec& spec) {
  std::ostringstream f;
  f.precision(17);
  f << "# graintwin diagnose: what --resume continues (the model's campaign: "
       "baseline/campaign.toml)\n[diagnose]\nbudget = "
    << spec.budget << "\ncandidates = " << spec.candidates << "\nrounds = " << spec.rounds
    << "\nalpha = " << spec.alpha << "\n";
  return f.str();
}

void readDiagnosisFile(const std::string& path, DiagnosisSpec& spec) {
  const ConfigTable root = ConfigTable::fromFile(path);
  const ConfigTable d = root.table("diagnose");
  spec.budget = static_cast<int>(d.integer("budget", Range::closed(1, 100000)));
  spec.candidates = static_cast<int>(d.integer("candidates", Range::closed(1, 8)));
  spec.rounds = static_cast<int>(d.integer("rounds", Range::closed(1, 4)));
  spec.alpha = d.number("alpha", Range::open(0, 0.5));
  root.finish();
}

}  // namespace graintwin::diagnose
