#include "graintwin/calibrate/recording_check.h"

#include <sstream>

#include "graintwin/core/error.h"
#include "graintwin/core/number_text.h"
#include "graintwin/sim/rigs/drum_rig.h"
#include "graintwin/sim/rigs/hopper_rig.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/twin/experiment_source.h"
#include "graintwin/twin/rig_selection.h"

namespace graintwin::calibrate {

namespace {

void loadWith(const twin::ExperimentSource& e, const twin::RigSelection& rig,
              const CampaignSpec& spec, const std::vector<std::string>& extra) {
  std::vector<std::string> overrides = rig.overrides;
  overrides.insert(overrides.end(), spec.fixed.begin(), spec.fixed.end());
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  if (e.record.manifest.rig.type == ingest::RigType::hopper)
    sim::rigs::loadRigInputs(rig.rig_file, spec.material, overrides, sim::rigs::readHopperRig);
  else if (e.record.manifest.rig.type == ingest::RigType::rotating_drum)
    sim::rigs::loadRigInputs(rig.rig_file, spec.material, overrides, sim::rigs::readDrumRig);
  else
    sim::rigs::loadSlumpInputs(rig.rig_file, spec.material, overrides);
}

}  // namespace

void checkRecordings(const CampaignSpec& spec) {
  const std::string rigs_dir = spec.rigs_dir.empty() ? twin::bundledRigsDir() : spec.rigs_dir;
  for (const auto& path : spec.recordings) {
    twin::ExperimentSource e;
    twin::RigSelection rig;
    try {
      e = twin::openExperiment(path);
      rig = twin::selectRig(e.record.manifest, e.folder, spec.rig, rigs_dir);
      loadWith(e, rig, spec, {});
    } catch (const InputError& err) {
      GT_INPUT_ERROR((InputLocation{path, 0, 0, "RECORDING"}),
                     "the twin refuses this recording: " + std::string(err.what()));
    }
    for (const auto& p : spec.parameters)
      for (double v : {p.lo, p.hi}) {
        try {
          loadWith(e, rig, spec, {p.key + "=" + numberText(v)});
        } catch (const InputError& err) {
          GT_INPUT_ERROR((InputLocation{p.where, 0, 0, p.key}),
                         "at " + numberText(v) +
                             " (an end of its range) the rig or material is "
                             "refused for " +
                             path + ": " + err.detail());
        }
      }
  }
}

}  // namespace graintwin::calibrate
